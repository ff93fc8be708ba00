# tests of ShadeKit::IOGeometry

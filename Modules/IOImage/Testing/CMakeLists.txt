# tests of ShadeKit::IOImage

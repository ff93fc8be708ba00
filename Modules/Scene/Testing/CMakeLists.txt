# tests of ShadeKit::Scene

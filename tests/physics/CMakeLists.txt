# tests of physics/

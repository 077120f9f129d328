# tests of rotor/

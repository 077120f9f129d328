# tests of elements/

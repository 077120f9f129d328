# tests of app/

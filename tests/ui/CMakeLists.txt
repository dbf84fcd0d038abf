# tests of ui/

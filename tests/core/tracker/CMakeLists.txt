# tests/core/tracker

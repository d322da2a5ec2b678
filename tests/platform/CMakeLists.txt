# tests/platform

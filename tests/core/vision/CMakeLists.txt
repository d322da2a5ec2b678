# tests/core/vision

# tests/core/hand

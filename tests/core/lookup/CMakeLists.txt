# tests/core/lookup

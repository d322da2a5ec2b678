# tests/core/database

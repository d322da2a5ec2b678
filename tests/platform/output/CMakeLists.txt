# tests/platform/output

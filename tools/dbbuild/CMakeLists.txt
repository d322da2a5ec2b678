# tools/dbbuild

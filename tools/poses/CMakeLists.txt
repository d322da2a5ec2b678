# tools/poses

# tools/chromocap

x = max(1)

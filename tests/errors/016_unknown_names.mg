y = z + w

SetUnitSystem slug, ft, s

Variable t

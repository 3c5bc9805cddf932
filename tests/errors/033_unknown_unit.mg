Constant L = 2 meterz

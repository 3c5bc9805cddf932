Constant Input

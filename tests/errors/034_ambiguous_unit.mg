Constant w = 3 lb

Constant Len'

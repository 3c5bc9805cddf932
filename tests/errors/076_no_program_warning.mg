Variable u''
Input u = 1, tFinal = 1

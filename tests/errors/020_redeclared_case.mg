Constant R
Constant r

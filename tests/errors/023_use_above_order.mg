Variable s'
y = s''

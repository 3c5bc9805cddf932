x = 1
Quit
y = zz +

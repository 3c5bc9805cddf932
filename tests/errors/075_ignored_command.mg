Animate
Plot
SetWorkingDirectory C:\Users\me  % a path

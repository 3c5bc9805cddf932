x = 1 + &
    zz

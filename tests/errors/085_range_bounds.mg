Variable q{3:1}

Variable q{1:10001}

# (the swellcheck command line: being written)

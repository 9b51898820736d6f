outputs:
  ovalization: of

outputs:
  directory: results/$name-run

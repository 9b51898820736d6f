motions:
  m:
    law: table
    quantity: angle
    file: parts/bad_table.csv

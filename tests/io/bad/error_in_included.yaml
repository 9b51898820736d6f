# the error is in the included file
include: [parts/bad_material.yaml]
name: x

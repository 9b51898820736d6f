# part of include_cycle.yaml's test
include: include_cycle.yaml

include: [include_cycle_b.yaml]
name: cyc

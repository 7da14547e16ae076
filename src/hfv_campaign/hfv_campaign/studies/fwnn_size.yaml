# The FWNN's size against tracking error and control-step cost: HB on both channels with
# N rules (the paper's 10) on each centre layout of hfv_control.fwnn (lattice: the default
# Latin-hypercube lattice; halton: low-discrepancy; random: uniform, five centre seeds),
# N set alike in both channels (gains.*), paper scenario with eq. 60, flexible plant. The
# step cost is each run's median control-step wall time (velocity_step_us, altitude_step_us),
# which only the scalar engine measures (a batch steps every run's law at once).
name: fwnn_size
description: HB's FWNN size N and centre layout against tracking error and control-step cost
scenario: paper
engine: scalar
seed: 0
samples: 1
laws:
  - velocity: hb
    altitude: hb
    vary:
      gains.*.hb.centres: {grid: [lattice, halton]}
  - velocity: hb
    altitude: hb
    vary:
      gains.*.hb.centres: random
      gains.*.hb.centre_seed: {grid: [0, 1, 2, 3, 4]}
plants: [flexible]
vary:
  gains.*.hb.N: {grid: [2, 5, 10, 20, 40]}
figures: fwnn_size

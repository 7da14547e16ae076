# Does the verdict (HB vs TBC, both on the sensors' measured rates: derivatives measured, the
# default) change with sensor noise? Every sensor's noise and bias at 0, 0.1, 0.3 and 1 times
# hfv_plant.sensors.TYPICAL_ERRORS (the scenario's sensors.typical), each level flown with four
# seeds of the sensors' streams (sensors.seed; both laws see the same noise sequence per seed:
# paired); paper scenario with eq. 60, flexible plant, default gains. The batched engine reads
# noise-free sensors only, so this study flies run by run (engine: scalar). At level 0 the four
# seeds are the same noise-free run (a check that the seed alone changes nothing).
name: noise
description: HB vs TBC on measured rates under sensor noise 0-1x TYPICAL_ERRORS, four seeds each
scenario: paper
engine: scalar
seed: 0
samples: 1
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: tbc, altitude: tbc}
plants: [flexible]
vary:
  sensors.typical: {grid: [0.0, 0.1, 0.3, 1.0]}
  sensors.seed: {grid: [1, 2, 3, 4]}
figures: noise

# Two mistakes: a law's name misspelled, and a slave whose robot file is invalid.
name: bad_pair
description: a pair file with two mistakes, for the pair!() macro's errors
master: good.yaml
slave: negative_mass.yaml
law: symmetric_position_sevo
gains: { kp: 100, kv: 20 }

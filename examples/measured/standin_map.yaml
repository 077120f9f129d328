# Column map (docs/measurement-format.md) of the STAND-IN record that make_standin.py writes
# (standin_record.csv; not a rig measurement). `file` is relative to this map; rubsim measured,
# rubsim plot and rubsim compare take another with --file / as their argument.
description: STAND-IN record of the 12 mm rig at 500 rpm (examples/measured/make_standin.py)
file: standin_record.csv
delimiter: auto            # ';' detected
decimal: auto              # ',' detected (fields with commas and no points)
comment: '#'
time: {column: 'time [ms]', unit: ms}
time_offset: -0.25         # [s] the record's clock starts 250 ms before the model's t = 0
nan: skip                  # dropped samples (empty fields) are skipped and counted
columns:
  x: {column: 'probe x [um]', unit: um, offset: -12, at: auxiliary-bearing-disk}  # probe zero +12 um
  y: {column: 'probe y [um]', unit: um, at: auxiliary-bearing-disk}
  force: {column: 'load washer [kN]', unit: kN}
  speed: {column: 'speed [rpm]', unit: rpm}

# The paper's study at full length (Jang & Kim 2021, section 4). Every key can be overridden with
# `--config key=value` or a further `--configfile`; workflows/paper/README.md describes them.

# cases to run: "all" (the paper's seven) or a list of names v{speed m/s}_h{thickness m}_sf{sigma_f MPa}
cases: all

# simulated time per case [s]
duration: 300

# start-up transient left out of every statistic and spectrum [s] (results.csv states it per case)
transient: 60

# width of the ice domain across the drift [m]; null leaves spar-ice's own default (derived from h, E
# and the hull). Sets the spar-ice key named by width_key.
width: null
width_key: domain-width

# time-series sample interval [s] (ice loads are averaged over it); null: the scene's default
output_interval: null

# write a checkpoint every this many simulated seconds (null or 0: none); a stopped run resumes from it
checkpoint_every: 10

# the hull's start: pilot (a pilot_duration-s run of the case from rest; the case starts at the static
# equilibrium under the pilot's window mean ice load), rest, or from:DIR (the mean load of DIR/{case}/summary.ini,
# an earlier study's runs). The paper: "the initial surge position of the structure is properly set so that the
# structural dynamic motion reaches the steady state earlier".
initial_offset: pilot
pilot_duration: 20

# OpenMP threads per spar-ice run, and per calibration (null: the same as threads)
threads: 2
calibration_threads: null

# the sheet's Young's modulus that the calibration targets [Pa] (the paper's Table 1: 4 GPa)
elastic_modulus: 4.0e9

# extra arguments for `icebond calibrate` (e.g. "--tolerance 0.02"); empty: IceBond's defaults
calibration_args: ""

# floater definition file for every case (docs/floaters.md); null: spar-ice's default, the shipped Arctic Spar
floater: null

# further spar-ice keys for every case, e.g. {dt: 2.0e-5}
extra_set: {}

# Welch segment length for the spectra [s]; null: the whole post-transient record in one Hann segment
psd_segment: null

# IceBond binary; null: build/icebond of this repository
icebond: null

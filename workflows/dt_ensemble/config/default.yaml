# The ensemble of docs/paper_study.md ("Ensemble"): 4 members 1 mm apart at 0.5 and 0.25 of the lattice
# limit, 3.2 s each, compared over 1.5-3.13 s. About 15 min per member at 0.5 on one core of the 2-core VM.
icebond: null          # the IceBond binary (null: build/icebond of this repository)
members: 4             # runs per dt-fraction
gap: 0.020             # ice-gap of member 0 [m]
gap_step: 0.001        # ice-gap step between members [m]
fractions: [0.5, 0.25] # dt-fraction of each ensemble (0.5: spar-ice's default)
duration: 3.2          # simulated time per run [s]
window: [1.5, 3.13]    # statistics window [s]
threads: 1             # OpenMP threads per run (members run in parallel with --cores)
extra_set: {}          # further spar-ice keys for every run, e.g. {ice-speed: 0.3}

# A tiny study that exercises every rule in seconds per case (CI: workflows/paper/test_tiny.sh).
# Its numbers mean nothing physically: 0.4 s of a 10 m wide domain (at 0.1 m/s the ice reaches the hull at 0.31 s).
cases: all
duration: 0.4
transient: 0.1
width: 10
output_interval: 0.01
checkpoint_every: 0.15
threads: 1
pilot_duration: 0.3

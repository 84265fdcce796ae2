# A tiny ensemble that exercises every rule in seconds (CI: workflows/dt_ensemble/test_tiny.sh). Its
# numbers mean nothing physically: a 3 m sheet pushed rigidly onto the cone for 0.14 s.
members: 2
gap: 0.01
fractions: [0.5, 0.25]
duration: 0.14
window: [0.03, 0.14]
extra_set: {domain-width: 8, upstream-length: 3, lateral-boundary: free, feed: "no", initial-sheet: upstream,
            output-interval: 0.001, floater: design, mooring: spring}

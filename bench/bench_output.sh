# Readers of `hydem bench` output, sourced by the bench scripts so that its format is read
# in one place. Each reads a saved bench output file.
#   bench_field FILE THREADS COLUMN  -> that column of the first scene's row for THREADS
#                                       (2 = particle-steps/s, 4 = mean contacts,
#                                       5 = wall seconds)
#   bench_handoff FILE               -> the median cross-core hand-off [ns] that
#                                       build/bench/core_handoff printed into FILE
#   bench_step_and_skin FILE         -> "dt skin": the time step [s] and skin [m] it printed
bench_field() {
  awk -v t="$2" -v c="$3" '$1 == t && $2 ~ /^[0-9.e+]+$/ { print $c; exit }' "$1"
}
bench_handoff() {
  awk '/hand-off/ && /median/ { print $(NF-6); exit }' "$1"
}
bench_step_and_skin() {  # FILE -> "dt skin" of the first scene, as printed
  awk '/^time step .* s, neighbor skin .* m$/ { print $3, $7; exit }' "$1"
}

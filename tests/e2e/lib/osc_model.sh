# tests/e2e/lib/osc_model.sh - osc_model LINE...: the oscillator (m x'' = -k x, k in N/m, x in m)
# that run_bad_input.sh, run_bad_input_py.sh and run_bad_input_m.sh give bad input, with its first
# output list, followed by the LINEs (more outputs, the ODE statements)
osc_model() {
    cat <<'EOF2'
Constant k = 4 N/m, m = 2 kg
Variable x''
x'' = -k/m*x
Input x = 0.1 m, x' = 0 m/s, tFinal = 1 s, tStep = 0.1 s
Output t s, x m
EOF2
    for line in "$@"; do echo "$line"; done
}

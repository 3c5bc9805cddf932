# tests/fuzz/mutate.awk - deterministic mutants of one script, for tests/e2e/mutants.sh.
#   awk -v seed=S -v n=N -v out=PREFIX -f mutate.awk FILE
# writes PREFIX.1.mg ... PREFIX.N.mg, each FILE with 1 to 3 mutations drawn from a generator
# seeded with S (Park-Miller, exact in any awk's doubles, so the same on every machine):
#   character deleted or inserted; a token of the language inserted or dropped (`(`, `>`, `'`,
#   `=`, `,`, `Dt(`, ...); a line duplicated, deleted, moved or swapped with another (a later
#   statement then uses what an earlier one should have defined, or one fails first); a name
#   replaced by another name of the script; the file truncated.
function rnd(k) {               # 0 .. k-1
    state = (state * 16807) % 2147483647
    return int(state / 2147483647 * k)
}
function pickline(   i, tries) {   # a non-empty line if there is one
    for (tries = 0; tries < 8; tries++) {
        i = 1 + rnd(nl)
        if (length(L[i]) > 0) return i
    }
    return i
}
function ins(i, p, s) { L[i] = substr(L[i], 1, p) s substr(L[i], p + 1) }
function delline(i,   j) { for (j = i; j < nl; j++) L[j] = L[j + 1]; delete L[nl]; nl-- }
function insline(i, s,   j) { for (j = nl; j >= i; j--) L[j + 1] = L[j]; L[i] = s; nl++ }
function mutate(   op, i, j, p, s, t, k, c, pos, cnt) {
    if (nl == 0) { L[1] = substr(chars, 1 + rnd(length(chars)), 1); nl = 1; return }
    op = rnd(11)
    i = pickline()
    if (op == 0) {                              # delete a character
        if (length(L[i]) > 0) { p = rnd(length(L[i])); L[i] = substr(L[i], 1, p) substr(L[i], p + 2) }
    } else if (op == 1) {                       # insert a character
        ins(i, rnd(length(L[i]) + 1), substr(chars, 1 + rnd(length(chars)), 1))
    } else if (op == 2 || op == 3) {            # insert a token, or a name of the script
        if (op == 3 && nw > 0) s = W[1 + rnd(nw)]
        else s = TOK[1 + rnd(ntok)]
        ins(i, rnd(length(L[i]) + 1), s)
    } else if (op == 4 || op == 5) {            # drop a token (op 5: a name)
        if (op == 5 && nw > 0) t = W[1 + rnd(nw)]
        else t = DROP[1 + rnd(ndrop)]
        cnt = 0; s = L[i]
        while ((pos = index(s, t)) > 0) { cnt++; s = substr(s, pos + 1) }
        if (cnt == 0) { if (length(L[i]) > 0) { p = rnd(length(L[i])); L[i] = substr(L[i], 1, p) substr(L[i], p + 2) }; return }
        k = 1 + rnd(cnt); s = L[i]; p = 0
        for (c = 0; c < k; c++) { pos = index(substr(s, p + 1), t); p += pos }
        L[i] = substr(s, 1, p - 1) substr(s, p + length(t))
    } else if (op == 6) {                       # duplicate a line
        insline(i + 1, L[i])
    } else if (op == 7) {                       # delete a line
        delline(i)
    } else if (op == 8) {                       # move a line elsewhere, or swap two lines
        j = 1 + rnd(nl)
        if (rnd(2)) { s = L[i]; L[i] = L[j]; L[j] = s }
        else { s = L[i]; delline(i); if (j > nl + 1) j = nl + 1; insline(j, s) }
    } else if (op == 9) {                       # replace a name by another name of the script
        if (nw > 1) {
            t = W[1 + rnd(nw)]; s = W[1 + rnd(nw)]
            pos = index(L[i], t)
            if (pos > 0) L[i] = substr(L[i], 1, pos - 1) s substr(L[i], pos + length(t))
            else ins(i, rnd(length(L[i]) + 1), s)
        }
    } else {                                    # truncate the file inside a line
        while (nl > i) delline(nl)
        L[i] = substr(L[i], 1, rnd(length(L[i]) + 1))
    }
}
BEGIN {
    chars = "()<>'=,.*/+-^[]{};:&%\"#$!?@0123456789 \tabxyzNQ_"
    ntok = split("( ) > ' = , Dt( := >> 0> & ; % [ ] . * ^ - / + {1:3} N No t pi 1 0 1.5 E9 '' m kg deg Dt(,N) D( Explicit( Cross( Dot( Nx> System. .GetVelocity(N) .SetMass(m) .Translate(No,0>) .RotateZ(N,q) .AddForce( ODE() Input Output Variable Constant Particle RigidBody Point", TOK, " ")
    ndrop = split("( ) > ' = , Dt( * + - . [ ] ^ / :", DROP, " ")
    state = (seed % 2147483646) + 1
    for (k = 0; k < 3; k++) rnd(2)
}
{ L[++nl] = $0; ORIG[nl] = $0
  s = $0
  while (match(s, /[A-Za-z_][A-Za-z0-9_]*/)) {
      w = substr(s, RSTART, RLENGTH)
      if (!(w in SEEN)) { SEEN[w] = 1; W[++nw] = w }
      s = substr(s, RSTART + RLENGTH)
  }
}
END {
    n0 = nl
    for (m = 1; m <= n; m++) {
        nl = n0
        for (k = 1; k <= n0; k++) L[k] = ORIG[k]
        for (k = n0 + 1; k in L; k++) delete L[k]
        times = 1 + rnd(3)
        for (k = 0; k < times; k++) mutate()
        f = out "." m ".mg"
        printf "" > f
        for (k = 1; k <= nl; k++) print L[k] > f
        close(f)
    }
}

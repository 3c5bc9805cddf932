// bench/simbody_chain3d.cpp - the 3-D chain of bench/gen_chain.sh built with Simbody
// (Debian libsimbody-dev), the O(n) multibody engine under OpenSim: n bodies on Pin
// mobilizers (their Z axes turned onto the parent's X or Y axis, in turn), each with mass
// mB, mass centre (a, 0, -L/2) in the body and the same full inertia about it, gravity
// -g*Z.  The constants are those gen_chain.sh writes.
//
//   simbody_chain3d N check < DUMP   DUMP: `harness dump K` of mgc's chain3d_N (pairs of
//                                    lines y, dy); prints the largest difference between
//                                    Simbody's and mgc's accelerations, relative to
//                                    max(1, |dy|), and exits 1 above 1e-9
//   simbody_chain3d N time [EVALS]   ns per forward-dynamics evaluation: set q and u,
//                                    realize Stage::Acceleration (Simbody's O(n) articulated-
//                                    body pass), read udot; median of 31 batches over 256
//                                    random states, as bench/harness.c times mgc
//
// g++ -O2 -I/usr/include/simbody bench/simbody_chain3d.cpp -lSimTKsimbody -lSimTKmath -lSimTKcommon
#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

using namespace SimTK;

static const double mB = 1, L = 0.4, A = 0.02, G = 9.81;
static const double Ixx = 0.02, Iyy = 0.022, Izz = 0.004, Ixy = 0.001, Iyz = 0.0005, Izx = 0.0008;

static double now_ns()
{
    timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static double urand(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        std::fprintf(stderr, "usage: simbody_chain3d N check < DUMP | N time [EVALS]\n");
        return 2;
    }
    int n = std::atoi(argv[1]);
    const char *mode = argv[2];
    if (n < 1) {
        std::fprintf(stderr, "simbody_chain3d: bad N\n");
        return 2;
    }

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity gravity(forces, matter, Vec3(0, 0, -G));

    // inertia about the body origin from the one about the mass centre (matrix entries,
    // as MotionGenesis's SetMassInertia takes them: xx, yy, zz, xy, xz, yz)
    Vec3 com(A, 0, -L / 2);
    Inertia Icm(Ixx, Iyy, Izz, Ixy, Izx, Iyz);
    Body::Rigid body(MassProperties(mB, com, Icm.shiftFromMassCenter(com, mB)));
    // a Pin turns about Z of its frames: Z onto X (odd bodies) or onto Y (even bodies)
    Rotation toX(Pi / 2, YAxis), toY(-Pi / 2, XAxis);

    std::vector<MobilizedBody::Pin> mob;
    mob.reserve((size_t)n);
    MobilizedBody *parent = &matter.Ground();
    for (int i = 0; i < n; i++) {
        const Rotation &R = i % 2 == 0 ? toX : toY;
        Vec3 at = i == 0 ? Vec3(0) : Vec3(0, 0, -L);
        mob.emplace_back(*parent, Transform(R, at), body, Transform(R, Vec3(0)));
        parent = &mob.back();
    }
    State state = system.realizeTopology();

    if (std::strcmp(mode, "check") == 0) {
        std::vector<double> y(2 * (size_t)n), dy(2 * (size_t)n);
        double worst = 0;
        int rows = 0;
        for (;;) {
            bool ok = true;
            for (int i = 0; i < 2 * n && ok; i++)
                ok = std::scanf("%lf", &y[(size_t)i]) == 1;
            for (int i = 0; i < 2 * n && ok; i++)
                ok = std::scanf("%lf", &dy[(size_t)i]) == 1;
            if (!ok)
                break;
            for (int i = 0; i < n; i++) {
                mob[(size_t)i].setOneQ(state, 0, y[(size_t)i]);
                mob[(size_t)i].setOneU(state, 0, y[(size_t)(n + i)]);
            }
            system.realize(state, Stage::Acceleration);
            const Vector &ud = state.getUDot();
            double big = 1;
            for (int i = 0; i < 2 * n; i++)
                big = std::max(big, std::fabs(dy[(size_t)i]));
            for (int i = 0; i < n; i++) {
                double e = std::fabs(ud[mob[(size_t)i].getFirstUIndex(state)] - dy[(size_t)(n + i)]) / big;
                worst = std::max(worst, e);
            }
            rows++;
        }
        std::printf("simbody_maxerr=%.2e states=%d %s\n", worst, rows, rows > 0 && worst <= 1e-9 ? "ok" : "FAIL");
        return rows > 0 && worst <= 1e-9 ? 0 : 1;
    }
    if (std::strcmp(mode, "time") == 0) {
        long evals = argc > 3 ? std::atol(argv[3]) : 20000;
        const int NS = 256, BATCHES = 31;
        long per = evals / BATCHES + 1;
        std::vector<std::vector<double>> Y(NS, std::vector<double>(2 * (size_t)n));
        for (auto &v : Y)
            for (int i = 0; i < 2 * n; i++)
                v[(size_t)i] = i < n ? urand(-Pi, Pi) : urand(-2, 2);
        double sink = 0, tb[BATCHES];
        for (int b = -1; b < BATCHES; b++) {          // b = -1: warm-up
            double t0 = now_ns();
            for (long k = 0; k < per; k++) {
                const std::vector<double> &v = Y[(size_t)(k % NS)];
                Vector &q = state.updQ(), &u = state.updU();
                for (int i = 0; i < n; i++) {
                    q[i] = v[(size_t)i];
                    u[i] = v[(size_t)(n + i)];
                }
                system.realize(state, Stage::Acceleration);
                sink += state.getUDot()[n - 1];
            }
            if (b >= 0)
                tb[b] = (now_ns() - t0) / (double)per;
        }
        std::sort(tb, tb + BATCHES);
        std::printf("simbody_ns=%.1f evals=%ld (sink %g)\n", tb[BATCHES / 2], per * BATCHES, sink > 0 ? 1.0 : 0.0);
        return 0;
    }
    std::fprintf(stderr, "simbody_chain3d: unknown mode '%s'\n", mode);
    return 2;
}

/* The floor the DSMC kernel is measured against: the leanest collision
 * loop of one elastic species (no shear, no sampling, no energy
 * accounting, no cells), N particles, candidates drawn 64 at a time with
 * their velocities prefetched a batch ahead, accepted with |g| / g_max
 * (g_max fixed at five thermal widths), the impulse (g - |g| n) / 2 with n
 * uniform on the sphere (Marsaglia's polar method). Built and run by
 * benchmarks/bench_floor.py:
 *     floor N CANDIDATES SEED  ->  prints "seconds collisions"
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static uint64_t s[4];

static inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

static inline uint64_t next(void) {                 /* xoshiro256** */
    uint64_t r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45);
    return r;
}

static inline double unit(void) { return (next() >> 11) * 0x1.0p-53; }

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: floor N CANDIDATES SEED\n"); return 2; }
    long n = atol(argv[1]), total = atol(argv[2]);
    uint64_t z = strtoull(argv[3], 0, 10);
    for (int i = 0; i < 4; i++) {                     /* SplitMix64 seeding */
        z += 0x9E3779B97F4A7C15ULL;
        uint64_t x = z;
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL; x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
        s[i] = x ^ (x >> 31);
    }
    double *v = malloc(3 * n * sizeof *v);
    for (long k = 0; k < 3 * n; k += 2) {             /* Maxwellian, unit thermal width */
        double a = unit(), b = unit(), r = sqrt(-2 * log(1 - a));
        v[k] = r * cos(2 * M_PI * b);
        if (k + 1 < 3 * n) v[k + 1] = r * sin(2 * M_PI * b);
    }
    const double gmax = 5 * sqrt(2.0), gmax2 = gmax * gmax;
    enum { B = 64 };
    long pick[2][B], collisions = 0;
    double g2b[B];
    double t0 = now();
    for (long done = 0; done < total; done += B) {
        for (int b = 0; b < B; b++) {
            uint64_t r = next();
            long k = (long)(((r >> 32) * (uint64_t)n) >> 32), l = (long)(((r & 0xffffffffULL) * (uint64_t)(n - 1)) >> 32);
            if (l >= k) l++;
            pick[0][b] = k; pick[1][b] = l;
            __builtin_prefetch(v + 3 * k); __builtin_prefetch(v + 3 * l);
        }
        for (int b = 0; b < B; b++) {
            double *a = v + 3 * pick[0][b], *c = v + 3 * pick[1][b];
            double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
            g2b[b] = gx * gx + gy * gy + gz * gz;
        }
        int changed = 0;
        for (int b = 0; b < B; b++) {
            double *a = v + 3 * pick[0][b], *c = v + 3 * pick[1][b];
            double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
            double g2 = changed ? gx * gx + gy * gy + gz * gz : g2b[b], u = unit();
            if (u * u * gmax2 >= g2) continue;
            double x, y, q;
            do { x = 2 * unit() - 1; y = 2 * unit() - 1; q = x * x + y * y; } while (q >= 1);
            double f = 2 * sqrt(1 - q), nx = x * f, ny = y * f, nz = 1 - 2 * q, g = sqrt(g2);
            double hx = 0.5 * (gx - g * nx), hy = 0.5 * (gy - g * ny), hz = 0.5 * (gz - g * nz);
            a[0] -= hx; a[1] -= hy; a[2] -= hz; c[0] += hx; c[1] += hy; c[2] += hz;
            collisions++;
            changed = 1;
        }
    }
    double t1 = now();
    printf("%.6f %ld\n", t1 - t0, collisions);
    free(v);
    return 0;
}

/* A prototype of a velocity-class majorant for one elastic species, against
 * the single-bound scheme of benchmarks/floor.c, in one process:
 *     classes N COLLISIONS SEED  ->  one line per scheme: acceptance, ns per
 *                                    collision, collisions per unit time
 * Scheme "pair": candidates uniform over pairs, accepted with |g| / g_max
 * (g_max = 5 sqrt 2 thermal widths, the floor's). Scheme "classes": each
 * particle sits in a speed class c (its speed <= E_c, edges geometric), in a
 * slot of that class's fixed-capacity segment; a candidate's first particle is
 * a slot drawn with probability proportional to E_c (Walker's alias table over
 * the classes, fixed: capacities and edges do not move), an empty slot is a
 * rejection, the second particle is uniform over all N (itself: a
 * rejection), and the pair is
 * accepted with |g| / (E_c(k) + E_c(l)) >= |g| / (|V_k| + |V_l|). Collided
 * particles move to their new class at once (swap-remove, append): the slots
 * drawn ahead stay valid proposals, since a slot's rate does not depend on
 * who holds it. Both schemes must give the same collisions per unit time,
 * N (N - 1)/2 <|g|> = N (N - 1)/2 4/sqrt(pi) (unit thermal width).
 * Timing probes: -DNO_RECLASS (classes) and -DNO_MOVE (segments) leave the
 * particles where they are after a collision: wrong, but what the moves cost. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static uint64_t s[4];
static inline uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
static inline uint64_t next(void) {
    uint64_t r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45);
    return r;
}
static inline double unit(void) { return (next() >> 11) * 0x1.0p-53; }
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }

static void seed(uint64_t z) {
    for (int i = 0; i < 4; i++) {
        z += 0x9E3779B97F4A7C15ULL;
        uint64_t x = z;
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL; x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
        s[i] = x ^ (x >> 31);
    }
}

static void maxwellian(double *v, long n) {
    for (long k = 0; k < 3 * n; k += 2) {
        double a = unit(), b = unit(), r = sqrt(-2 * log(1 - a));
        v[k] = r * cos(2 * M_PI * b);
        if (k + 1 < 3 * n) v[k + 1] = r * sin(2 * M_PI * b);
    }
}

static inline void scatter(double *a, double *c, double gx, double gy, double gz, double g2) {
    double x, y, q;
    do { x = 2 * unit() - 1; y = 2 * unit() - 1; q = x * x + y * y; } while (q >= 1);
    double f = 2 * sqrt(1 - q), nx = x * f, ny = y * f, nz = 1 - 2 * q, g = sqrt(g2);
    double hx = 0.5 * (gx - g * nx), hy = 0.5 * (gy - g * ny), hz = 0.5 * (gz - g * nz);
    a[0] -= hx; a[1] -= hy; a[2] -= hz; c[0] += hx; c[1] += hy; c[2] += hz;
}

enum { B = 64 };

static void pair_scheme(long n, long want, uint64_t sd, int raise) {
    seed(sd);
    double *v = malloc(3 * n * sizeof *v);
    maxwellian(v, n);
    double gmax = 5 * sqrt(2.0), gmax2 = gmax * gmax;
    double sum_gmax = 0;                 /* with `raise`, the bound moves: time is the sum of 1/rate */
    long pick[2][B], collisions = 0, candidates = 0;
    double g2b[B], t0 = now();
    while (collisions < want) {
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
            sum_gmax += 1 / gmax;
            if (raise && g2 > gmax2) { gmax = sqrt(g2); gmax2 = g2; }   /* the kernel's rule: raised, accepted */
            else if (u * u * gmax2 >= g2) continue;
            scatter(a, c, gx, gy, gz, g2);
            collisions++;
            changed = 1;
        }
        candidates += B;
    }
    double sec = now() - t0, time = sum_gmax / (0.5 * n * (n - 1.0));
    printf(raise ? "kernel   acceptance %.3f  %.1f ns/collision  collisions per unit time / (N(N-1)/2 <|g|>) %.5f  (the largest |g| seen)\n"
                 : "pair     acceptance %.3f  %.1f ns/collision  collisions per unit time / (N(N-1)/2 <|g|>) %.5f\n",
           (double)collisions / candidates, 1e9 * sec / collisions, collisions / time / (0.5 * n * (n - 1.0) * 4 / sqrt(M_PI)));
    free(v);
}

#define K 18
static double edge[K], edge2[K];        /* class bounds on the speed, and squared */
static long off[K], cap[K], cnt[K];      /* each class's segment of the slots */
static int32_t *slot;                    /* particle in each slot */
static int32_t *where;                   /* slot of each particle */
static uint8_t *cls;                     /* class of each particle */
static double alias_p[K]; static int alias_j[K];

static int class_of(double sp2, int from) {   /* the lowest class with room whose bound holds sp2 */
    int c = from;
    while (c > 0 && edge2[c - 1] >= sp2) c--;
    while (edge2[c] < sp2) c++;
    return c;
}

static void place(int32_t k, int c) {
    while (cnt[c] == cap[c]) c++;       /* full: a higher bound is as valid */
    long at = off[c] + cnt[c]++;
    slot[at] = k; where[k] = (int32_t)at; cls[k] = (uint8_t)c;
}

static void lift(int32_t k) {           /* out of its slot (swap-remove) */
    int c = cls[k];
    long at = where[k], last = off[c] + --cnt[c];
    int32_t m = slot[last];
    slot[at] = m; where[m] = (int32_t)at; slot[last] = -1;
}

static void reclass(int32_t k, const double *v) {
    double sp2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    int c = cls[k];
    if (sp2 <= edge2[c] && (c == 0 || sp2 > edge2[c - 1])) return;
    lift(k);
    place(k, class_of(sp2, c));
}

static void class_scheme(long n, long want, uint64_t sd, double ratio) {
    seed(sd);
    double *v = malloc(3 * n * sizeof *v);
    maxwellian(v, n);
    for (int c = 0; c < K; c++) edge[c] = 0.35 * pow(ratio, c);
    edge[K - 1] = 12.0;                 /* the open class: P(speed > 12) ~ 1e-30 per particle */
    for (int c = 0; c < K; c++) edge2[c] = edge[c] * edge[c];
    long count0[K] = {0};
    cls = malloc(n); where = malloc(n * sizeof *where);
    for (long k = 0; k < n; k++) {
        double *a = v + 3 * k;
        int c = class_of(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], K - 1);
        cls[k] = (uint8_t)c; count0[c]++;
    }
    long total = 0;
    for (int c = 0; c < K; c++) { cap[c] = count0[c] + count0[c] / 8 + 16; off[c] = total; total += cap[c]; cnt[c] = 0; }
    slot = malloc(total * sizeof *slot);
    for (long q = 0; q < total; q++) slot[q] = -1;
    for (long k = 0; k < n; k++) place((int32_t)k, cls[k]);
    /* Walker's alias table over the classes, weights cap_c E_c */
    double w[K], S = 0;
    for (int c = 0; c < K; c++) { w[c] = cap[c] * edge[c]; S += w[c]; }
    {
        double p[K]; int small[K], large[K], ns = 0, nl = 0;
        for (int c = 0; c < K; c++) { p[c] = w[c] * K / S; if (p[c] < 1) small[ns++] = c; else large[nl++] = c; }
        while (ns && nl) {
            int a = small[--ns], b = large[--nl];
            alias_p[a] = p[a]; alias_j[a] = b;
            p[b] -= 1 - p[a];
            if (p[b] < 1) small[ns++] = b; else large[nl++] = b;
        }
        while (nl) { int b = large[--nl]; alias_p[b] = 1; alias_j[b] = b; }
        while (ns) { int a = small[--ns]; alias_p[a] = 1; alias_j[a] = a; }
    }
    long pk[B], pl[B], collisions = 0, candidates = 0;
    double mb[B], t0 = now();
    while (collisions < want) {
        /* pass 1: the draws; the slots, the partners and the partners'
         * classes prefetched (the partner is uniform over all n and a draw
         * of the particle itself is a rejection, so no draw waits on k) */
        for (int b = 0; b < B; b++) {
            uint64_t r = next(), r2 = next();
            int j = (int)(((r >> 32) * (uint64_t)K) >> 32);
            int c = ((r & 0xffffffffULL) * 0x1.0p-32 < alias_p[j]) ? j : alias_j[j];
            pk[b] = off[c] + (long)(((r2 >> 32) * (uint64_t)cap[c]) >> 32);
            pl[b] = (long)(((r2 & 0xffffffffULL) * (uint64_t)n) >> 32);
            mb[b] = edge[c];
            __builtin_prefetch(slot + pk[b]); __builtin_prefetch(v + 3 * pl[b]); __builtin_prefetch(cls + pl[b]);
        }
        /* pass 1b: the slots are in cache: prefetch their particles */
        for (int b = 0; b < B; b++) {
            int32_t k = slot[pk[b]];
            if (k >= 0) __builtin_prefetch(v + 3 * (long)k);
        }
        /* pass 2: in order; a slot is read again, as it holds now */
        for (int b = 0; b < B; b++) {
            int32_t k = slot[pk[b]];
            long l = pl[b];
            if (k < 0 || l == k) continue;                                         /* empty slot, or itself */
            double *a = v + 3 * (long)k, *c = v + 3 * l;
            double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
            double g2 = gx * gx + gy * gy + gz * gz, M = mb[b] + edge[cls[l]], u = unit();
            if (u * u * M * M >= g2) continue;
            scatter(a, c, gx, gy, gz, g2);
#ifndef NO_RECLASS
            reclass(k, a);
            reclass((int32_t)l, c);
#endif
            collisions++;
        }
        candidates += B;
    }
    double sec = now() - t0, time = candidates / ((double)n * S);
    printf("classes  acceptance %.3f  %.1f ns/collision  collisions per unit time / (N(N-1)/2 <|g|>) %.5f  (ratio %.2f)\n",
           (double)collisions / candidates, 1e9 * sec / collisions, collisions / time / (0.5 * n * (n - 1.0) * 4 / sqrt(M_PI)), ratio);
    free(v); free(cls); free(where); free(slot);
}


/* Scheme "segments": the velocities themselves sit in the classes' slots, so
 * nothing is looked up through an index: class c holds slots off_c ..
 * off_c + cap_c - 1, the first cnt_c occupied and the rest zero. A candidate
 * is two slots, the first drawn with probability proportional to E_c, the
 * second uniform over all slots; an empty one is a rejection, and the
 * second's class follows from its slot. A collided particle moves to its new
 * class by two record copies (it, and its old class's last particle into its
 * place), both where the loop has just been. */
static double *sv;                       /* the slots' velocities (3 per slot) */
static long seg_off[K + 1];

static inline int class_at(long q) {     /* the class holding slot q */
    int c = 0;
    for (int j = 1; j < K; j++) c += q >= seg_off[j];
    return c;
}

static inline int class_count(double sp2) {   /* the class of sp2, without a branch: edges below it */
    int c = 0;
    for (int j = 0; j < K - 1; j++) c += sp2 > edge2[j];
    return c;
}

static inline long seg_move(long p, int from, double sp2) {   /* the slot the particle at p moves to */
    int c = class_count(sp2);
    if (c == from) return p;
    while (cnt[c] == cap[c]) c++;
    if (c == from) return p;
    long to = seg_off[c] + cnt[c]++, last = seg_off[from] + --cnt[from];
    double *a = sv + 3 * p, *d = sv + 3 * to, *e = sv + 3 * last;
    d[0] = a[0]; d[1] = a[1]; d[2] = a[2];
    a[0] = e[0]; a[1] = e[1]; a[2] = e[2];
    e[0] = e[1] = e[2] = 0.0;
    return to;
}

static void segment_scheme(long n, long want, uint64_t sd, double ratio) {
    seed(sd);
    double *v = malloc(3 * n * sizeof *v);
    maxwellian(v, n);
    for (int c = 0; c < K; c++) edge[c] = 0.35 * pow(ratio, c);
    edge[K - 1] = 12.0;
    for (int c = 0; c < K; c++) edge2[c] = edge[c] * edge[c];
    long count0[K] = {0};
    int *c0 = malloc(n * sizeof *c0);
    for (long k = 0; k < n; k++) {
        double *a = v + 3 * k;
        c0[k] = class_of(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], K - 1);
        count0[c0[k]]++;
    }
    long total = 0;
    for (int c = 0; c < K; c++) { cap[c] = count0[c] + count0[c] / 8 + 16; seg_off[c] = total; total += cap[c]; cnt[c] = 0; }
    seg_off[K] = total;
    sv = calloc(3 * total, sizeof *sv);
    for (long k = 0; k < n; k++) {
        long at = seg_off[c0[k]] + cnt[c0[k]]++;
        sv[3 * at] = v[3 * k]; sv[3 * at + 1] = v[3 * k + 1]; sv[3 * at + 2] = v[3 * k + 2];
    }
    double w[K], S = 0;
    for (int c = 0; c < K; c++) { w[c] = cap[c] * edge[c]; S += w[c]; }
    {
        double p[K]; int small[K], large[K], ns = 0, nl = 0;
        for (int c = 0; c < K; c++) { p[c] = w[c] * K / S; if (p[c] < 1) small[ns++] = c; else large[nl++] = c; }
        while (ns && nl) {
            int a = small[--ns], b = large[--nl];
            alias_p[a] = p[a]; alias_j[a] = b;
            p[b] -= 1 - p[a];
            if (p[b] < 1) small[ns++] = b; else large[nl++] = b;
        }
        while (nl) { int b = large[--nl]; alias_p[b] = 1; alias_j[b] = b; }
        while (ns) { int a = small[--ns]; alias_p[a] = 1; alias_j[a] = a; }
    }
    long pk[B], pl[B], collisions = 0, candidates = 0;
    int ck[B];
    double t0 = now();
    while (collisions < want) {
        for (int b = 0; b < B; b++) {
            uint64_t r = next(), r2 = next();
            int j = (int)(((r >> 32) * (uint64_t)K) >> 32);
            int c = ((r & 0xffffffffULL) * 0x1.0p-32 < alias_p[j]) ? j : alias_j[j];
            ck[b] = c;
            pk[b] = seg_off[c] + (long)(((r2 >> 32) * (uint64_t)cap[c]) >> 32);
            pl[b] = (long)(((r2 & 0xffffffffULL) * (uint64_t)total) >> 32);
            __builtin_prefetch(sv + 3 * pk[b]); __builtin_prefetch(sv + 3 * pl[b]);
        }
        for (int b = 0; b < B; b++) {
            long p = pk[b], q = pl[b];
            int c = ck[b], d = class_at(q);
            if (p >= seg_off[c] + cnt[c] || q >= seg_off[d] + cnt[d] || p == q) continue;   /* empty, or itself */
            double *a = sv + 3 * p, *e = sv + 3 * q;
            double gx = a[0] - e[0], gy = a[1] - e[1], gz = a[2] - e[2];
            double g2 = gx * gx + gy * gy + gz * gz, M = edge[c] + edge[d], u = unit();
            if (u * u * M * M >= g2) continue;
            scatter(a, e, gx, gy, gz, g2);
            /* p's particle moves first; if q held its old class's last particle, that one is at p now */
            double s2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
#ifdef NO_MOVE
            (void)s2; collisions++; continue;
#endif
            long np = seg_move(p, c, s2);
            if (q == seg_off[c] + cnt[c] && np != p) q = p;        /* q was the last of p's class: it sits at p now */
            double t2 = sv[3 * q] * sv[3 * q] + sv[3 * q + 1] * sv[3 * q + 1] + sv[3 * q + 2] * sv[3 * q + 2];
            seg_move(q, class_at(q), t2);
            collisions++;
        }
        candidates += B;
    }
    double sec = now() - t0, time = candidates / ((double)total * S);
    double rate = 0.5 * n * (n - 1.0) * 4 / sqrt(M_PI);
    printf("segments acceptance %.3f  %.1f ns/collision  collisions per unit time / (N(N-1)/2 <|g|>) %.5f  (ratio %.2f)\n",
           (double)collisions / candidates, 1e9 * sec / collisions, collisions / time / rate, ratio);
    free(v); free(c0); free(sv);
}


/* Scheme "tail": one bound B for all pairs, as the single-bound loop, but B
 * below the largest |g| (a few thermal widths) and exact all the same: a
 * pair with |g| > B needs the extra rate |g| - B, and since |g| <= |V_k| +
 * |V_l| that is at most (|V_k| - B/2)+ + (|V_l| - B/2)+. The particles faster
 * than B/2 (a few percent) are kept in a list F as collisions move them; a
 * second, Poisson stream of candidates (k uniform in F, l uniform) at rate
 * X |F| (N - 1) per unit time (X a bound on |V| - B/2, here 12 - B/2) is
 * accepted with (|g| - B)+ / (X [k in F] + X [l in F]), and the main stream
 * with min(1, |g| / B). Its clock is redrawn whenever |F| changes. */
static int32_t *fpos; static int32_t *flist; static long fcount;

static inline void f_update(int32_t k, const double *v, double h2, int in) {   /* in: faster than B/2 before */
    double sp2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    int want = sp2 > h2;
    if (in == want) return;
    if (want) { fpos[k] = (int32_t)fcount; flist[fcount++] = k; }
    else { int32_t m = flist[--fcount]; flist[fpos[k]] = m; fpos[m] = fpos[k]; fpos[k] = -1; }
}

static void tail_scheme(long n, long want, uint64_t sd, double widths) {
    seed(sd);
    double *v = malloc(3 * n * sizeof *v);
    maxwellian(v, n);
    const double Bm = widths * sqrt(2.0), B2 = Bm * Bm, h = Bm / 2, h2 = h * h, X = 12.0 - h;
    fpos = malloc(n * sizeof *fpos); flist = malloc(n * sizeof *flist); fcount = 0;
    for (long k = 0; k < n; k++) fpos[k] = -1;
    for (long k = 0; k < n; k++) f_update((int32_t)k, v + 3 * k, h2, 0);
    const double main_rate = 0.5 * n * (n - 1.0) * Bm;          /* main candidates per unit time */
    double t = 0, dt_main = 1 / main_rate, next_x;
    #define XRATE ((double)fcount * X * (n - 1.0))
    next_x = fcount ? -log(1 - unit()) / XRATE : INFINITY;
    long pick[2][B], collisions = 0, candidates = 0, extra = 0;
    double g2b[B], t0 = now();
    while (collisions < want) {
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
            t += dt_main;
            while (next_x <= t) {                                 /* the tail's stream, in time order */
                extra++;
                long fsz = fcount;
                int32_t k = flist[(long)(((next() >> 32) * (uint64_t)fsz) >> 32)];
                long l = (long)(((next() >> 32) * (uint64_t)(n - 1)) >> 32);
                if (l >= k) l++;
                double *a = v + 3 * (long)k, *c = v + 3 * l;
                double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
                double g2 = gx * gx + gy * gy + gz * gz;
                double Mx = X * (1 + (fpos[l] >= 0));
                int hit = g2 > B2 && unit() * Mx < sqrt(g2) - Bm;
                if (hit) {
                    int in_l = fpos[l] >= 0;
                    scatter(a, c, gx, gy, gz, g2);
                    f_update(k, a, h2, 1); f_update((int32_t)l, c, h2, in_l);
                    collisions++;
                    changed = 1;
                }
                next_x += fcount ? -log(1 - unit()) / XRATE : INFINITY;  /* memoryless: redrawn from here */
            }
            double *a = v + 3 * pick[0][b], *c = v + 3 * pick[1][b];
            double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
            double g2 = changed ? gx * gx + gy * gy + gz * gz : g2b[b], u = unit();
            if (g2 < B2 && u * u * B2 >= g2) continue;
            long before = fcount;
            int in_k = a[0] * a[0] + a[1] * a[1] + a[2] * a[2] > h2, in_l = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] > h2;
            scatter(a, c, gx, gy, gz, g2);
            f_update((int32_t)pick[0][b], a, h2, in_k); f_update((int32_t)pick[1][b], c, h2, in_l);
            if (fcount != before) next_x = fcount ? t - log(1 - unit()) / XRATE : INFINITY;
            collisions++;
            changed = 1;
        }
        candidates += B;
    }
    double sec = now() - t0;
    printf("tail     acceptance %.3f  %.1f ns/collision  collisions per unit time / (N(N-1)/2 <|g|>) %.5f  (B %.1f widths sqrt 2, |F| %ld, tail stream %.1f%% of candidates)\n",
           (double)collisions / (candidates + extra), 1e9 * sec / collisions,
           collisions / t / (0.5 * n * (n - 1.0) * 4 / sqrt(M_PI)), widths, fcount, 100.0 * extra / (candidates + extra));
    free(v); free(fpos); free(flist);
}

int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: classes N COLLISIONS SEED\n"); return 2; }
    long n = atol(argv[1]), want = atol(argv[2]);
    uint64_t sd = strtoull(argv[3], 0, 10);
    pair_scheme(n, want, sd, 0);
    pair_scheme(n, want, sd, 1);
    tail_scheme(n, want, sd, 5.0);
    tail_scheme(n, want, sd, 4.0);
    tail_scheme(n, want, sd, 3.5);
    class_scheme(n, want, sd, 1.25);
    segment_scheme(n, want, sd, 1.25);
    segment_scheme(n, want, sd, 1.4);
    pair_scheme(n, want, sd + 1, 0);
    return 0;
}

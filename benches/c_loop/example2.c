/* The yardstick of the tracking lab's fixed step (issue 27, item 7): Example 2's closed loop
 * under RK4, written by hand in plain C as one would without a framework. The electric drive
 * (51), the reference model 400 / (s^2 + 40 s + 400) on random levels, the random disturbance
 * held 10 ms, the Figure 5 fuzzy sets (12 rules), controller II (44) with k_s from (50) and
 * the adaptation laws (48) with the projection (14)-(16); RK4 on the 28 states with the
 * parameters clamped into their bounds after each step; the summary's maxima, the control
 * energy by RK4's quadrature, the stability check on the sigma mode, and a trace row of 35
 * columns every RECORD_EVERY steps, as the lab records them.
 *
 * It is written as a careful C programmer would for speed, with the ideas any such loop uses
 * (so that the comparison measures the lab's layers, not a missing idea): only the rules that
 * fire are evaluated (at most four), only the parameters they move are stepped, and the random
 * levels are drawn once a level. The arctangent is the C library's.
 *
 * It is not a second model of the product: nothing in the page, the CLI or the tests uses it.
 * `cargo bench --bench steps` compiles it (cc -O2) and runs it beside the lab's own run of the
 * `example2` preset under `integrator.method = rk4`, and checks that both give the same
 * summary before it compares their speed.
 *
 * Usage: example2 RUNS RECORD_EVERY  -> one line of JSON: each run's milliseconds, and the
 * summary of the last run. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define M 12           /* rules: 2 sets of x times 6 of x' */
#define N (4 + 2 * M)  /* x, x', x_d, x_d', theta_f, theta_g */
#define COLUMNS (11 + 2 * M)

/* Example 2's numbers (report section 4.4). */
static const double T_END = 10.0, DT = 2e-5;
static const double FIVE_OVER_J = 5.0 / 0.1, G = 10.0 / 0.1;
static const double WN = 20.0, ZETA = 1.0, REF_AMP = 1.5, REF_PERIOD = 0.5;
static const double DIST_AMP = 100.0, DIST_PERIOD = 0.01;
static const uint64_t SEED = 1;
static const double MU = 250.0, S = 40.0, GAMMA_F = 5000.0, GAMMA_G = 1000.0;
static const double F_LO = -200.0, F_HI = 200.0, G_LO = 50.0, G_HI = 150.0;
static const double D_F = 50.0, D_G = 10.0, D = 100.0, G_LOWER = 50.0;
static const double EPS1 = 50.0, EPS2 = 100.0, EPS3 = 50.0, EPS4 = 50.0;
static const double RK4_LIMIT = 2.785293563405282;
static const double LIMIT = 1e4;

static uint64_t splitmix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* Uniform in [-1, 1) for sample `index` of `stream` (the lab's counter-based generator). */
static double uniform_pm1(uint64_t stream, uint64_t index) {
  uint64_t h = splitmix64(splitmix64(SEED ^ (stream * 0xD1B54A32D192ED03ull)) ^ index);
  return 2.0 * ((double)(h >> 11) * (1.0 / 9007199254740992.0)) - 1.0;
}

/* The firing sets of a shoulder-triangle partition on sorted centres `c` (a left shoulder, a
 * triangle on each inner centre, a right shoulder): at most two adjacent sets, their indices in
 * `set` and grades in `grade`; returns how many. */
static int fire(const double *c, int n, double v, int set[2], double grade[2]) {
  if (v <= c[0]) { set[0] = 0; grade[0] = 1.0; return 1; }
  if (v >= c[n - 1]) { set[0] = n - 1; grade[0] = 1.0; return 1; }
  int k = 0;
  while (v >= c[k + 1]) k++;
  double width = c[k + 1] - c[k];
  set[0] = k; grade[0] = (c[k + 1] - v) / width;
  set[1] = k + 1; grade[1] = (v - c[k]) / width;
  return 2;
}

/* The Figure 5 sets: x in N, P; x' in LN, MN, SN, SP, MP, LP. */
static const double CX[2] = {-1.5, 1.5};
static const double CV[6] = {-20.0, -5.0, -0.5, 0.5, 5.0, 20.0};

typedef struct {
  double e, sigma, u, k_s, eta;
} Sample;

/* (50) folded: k_s = p + q u_a^2 with p = a + c ||xi||^2, q = b + e ||xi||^2. */
static double GA, GB, GC, GE;

/* The parameters every stage of the step moved: the rules that fired in any stage. */
typedef struct {
  int list[4 * 4];
  int count;
  unsigned char marked[M];
} Touched;

/* The closed loop's derivative at the stage state `y + h kp` (kp: the previous stage's
 * derivative, zero but where it moved; NULL for the first stage), with the step's levels w
 * and eta. Writes the head of `k` and the rates of the rules that fire, marking them. */
static Sample rhs(const double *y, const double *kp, double h, double w, double eta, double *k,
                  Touched *touched) {
  double x = y[0], xdot = y[1], xd = y[2], xd_dot = y[3];
  if (kp) {
    x += h * kp[0];
    xdot += h * kp[1];
    xd += h * kp[2];
    xd_dot += h * kp[3];
  }
  double xd_dd = WN * WN * (w - xd) - 2.0 * ZETA * WN * xd_dot;
  double f = -FIVE_OVER_J * atan(5.0 * xdot);
  double e0 = x - xd, e1 = xdot - xd_dot;
  double sigma = e1 + S * e0, kte = S * e1;
  /* The regressor (12) on the (at most four) rules that fire. */
  int sx[2], sv[2], rule[4], fired = 0;
  double wx[2], wv[2], xi[4], tf[4], tg[4], sum = 0.0;
  int nx = fire(CX, 2, x, sx, wx), nv = fire(CV, 6, xdot, sv, wv);
  for (int i = 0; i < nx; i++)
    for (int j = 0; j < nv; j++) {
      rule[fired] = 6 * sx[i] + sv[j];
      sum += (xi[fired++] = wx[i] * wv[j]);
    }
  double f_hat = 0.0, g_hat = 0.0, norm_sq = 0.0;
  for (int r = 0; r < fired; r++) {
    int l = 4 + rule[r];
    tf[r] = kp ? y[l] + h * kp[l] : y[l];
    tg[r] = kp ? y[l + M] + h * kp[l + M] : y[l + M];
    xi[r] /= sum;
    f_hat += tf[r] * xi[r];
    g_hat += tg[r] * xi[r];
    norm_sq += xi[r] * xi[r];
  }
  double p = GA + GC * norm_sq, q = GB + GE * norm_sq;
  double u_a = (xd_dd - kte - f_hat) / g_hat;                            /* (42) */
  double u = (u_a - (MU / G_LOWER + p) * sigma) - q * sigma * u_a * u_a; /* (44), (47) */
  double k_s = p + q * u_a * u_a;                                        /* (50) */
  for (int r = 0; r < fired; r++) { /* (48) with Proj (14) */
    int l = rule[r];
    double af = GAMMA_F * sigma * xi[r], ag = GAMMA_G * sigma * u_a * xi[r];
    k[4 + l] = ((tf[r] <= F_LO && af < 0.0) || (tf[r] >= F_HI && af > 0.0)) ? 0.0 : af;
    k[4 + M + l] = ((tg[r] <= G_LO && ag < 0.0) || (tg[r] >= G_HI && ag > 0.0)) ? 0.0 : ag;
    if (!touched->marked[l]) {
      touched->marked[l] = 1;
      touched->list[touched->count++] = l;
    }
  }
  k[0] = xdot;
  k[1] = (f + eta) + G * u; /* (9) */
  k[2] = xd_dot;
  k[3] = xd_dd;
  return (Sample){e0, sigma, u, k_s, eta};
}

typedef struct {
  double max_abs_e, max_abs_e_after, max_abs_u, max_abs_sigma, max_k_s, energy, sum_e2;
  long steps, rows;
  int diverged;
  double *trace;
} Run;

/* A random level held from `until` on: drawn again only when the level ends. */
typedef struct {
  double value, until, amplitude, period;
  uint64_t stream;
} Level;

static double held(Level *l, double t) {
  if (t >= l->until) {
    double k = floor(t / l->period);
    l->value = l->amplitude * uniform_pm1(l->stream, (uint64_t)k);
    l->until = (k + 1.0) * l->period * (1.0 - 1e-12);
  }
  return l->value;
}

static void run(Run *r, int record_every) {
  static double k1[N], k2[N], k3[N], k4[N]; /* zero but where a step moved them */
  double y[N] = {0};
  for (int l = 0; l < M; l++) y[4 + M + l] = 150.0; /* theta_f(0) = 0, theta_g(0) = 150 */
  long total = (long)llround(T_END / DT);
  double sigma0 = 0.0, eps_total = EPS1 + EPS2 + EPS3 + EPS4;
  Level ref = {0, -INFINITY, REF_AMP, REF_PERIOD, 1}, dist = {0, -INFINITY, DIST_AMP, DIST_PERIOD, 2};
  Touched touched = {.count = 0};
  *r = (Run){.trace = r->trace};
  for (long n = 0; n <= total; n++) {
    double t = n * DT;
    double mid = t + 0.5 * DT;
    double w = held(&ref, mid), eta = held(&dist, mid);
    Sample s = rhs(y, NULL, 0.0, w, eta, k1, &touched);
    if (n == 0) sigma0 = s.sigma;
    if (n % record_every == 0 || n == total) {
      double bound = exp(-2.0 * MU * t) * sigma0 * sigma0 + eps_total / MU;
      double *row = r->trace + r->rows * COLUMNS, pe = 0.0;
      for (int l = 0; l < 2 * M; l++) pe += y[4 + l] * y[4 + l];
      double head[11] = {t, y[0], y[1], y[2], s.e, s.sigma, s.u, s.k_s, s.eta, bound, sqrt(pe)};
      for (int c = 0; c < 11; c++) row[c] = head[c];
      for (int l = 0; l < 2 * M; l++) row[11 + l] = y[4 + l];
      r->rows++;
      r->sum_e2 += s.e * s.e;
    }
    if (n == total) break;
    if (G * (MU / G_LOWER + s.k_s) * DT > RK4_LIMIT) { r->diverged = 1; break; }
    double ae = fabs(s.e);
    r->max_abs_e = fmax(r->max_abs_e, ae);
    if (t >= 0.5 - 1e-12) r->max_abs_e_after = fmax(r->max_abs_e_after, ae);
    r->max_abs_u = fmax(r->max_abs_u, fabs(s.u));
    r->max_abs_sigma = fmax(r->max_abs_sigma, fabs(s.sigma));
    r->max_k_s = fmax(r->max_k_s, s.k_s);
    double h = 0.5 * DT, u2 = s.u * s.u / 6.0;
    s = rhs(y, k1, h, w, eta, k2, &touched);
    u2 += s.u * s.u / 3.0;
    s = rhs(y, k2, h, w, eta, k3, &touched);
    u2 += s.u * s.u / 3.0;
    s = rhs(y, k3, DT, w, eta, k4, &touched);
    u2 += s.u * s.u / 6.0;
    r->energy += DT * u2;
    double sixth = DT / 6.0;
    for (int i = 0; i < 4; i++) y[i] += sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    for (int c = 0; c < touched.count; c++) {
      int l = touched.list[c];
      for (int g = 0; g < 2; g++) {
        int i = 4 + g * M + l;
        double v = y[i] + sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        y[i] = g ? fmin(fmax(v, G_LO), G_HI) : fmin(fmax(v, F_LO), F_HI);
        k1[i] = k2[i] = k3[i] = k4[i] = 0.0;
      }
      touched.marked[l] = 0;
    }
    touched.count = 0;
    r->steps++;
    if (!(fabs(y[0]) <= LIMIT) || !(fabs(y[1]) <= LIMIT)) { r->diverged = 1; break; }
  }
}

int main(int argc, char **argv) {
  int runs = argc > 1 ? atoi(argv[1]) : 9, every = argc > 2 ? atoi(argv[2]) : 250;
  if (runs < 1 || every < 1) return 2;
  double wf = sqrt((double)M) * (F_HI - F_LO), wg = sqrt((double)M) * (G_HI - G_LO);
  GA = (D_F * D_F / (2.0 * EPS1) + D * D / (4.0 * EPS4)) / G_LOWER;
  GB = D_G * D_G / (2.0 * EPS1) / G_LOWER;
  GC = wf * wf / (4.0 * EPS2) / G_LOWER;
  GE = wg * wg / (4.0 * EPS3) / G_LOWER;
  long rows = (long)llround(T_END / DT) / every + 2;
  Run r = {.trace = malloc(sizeof(double) * COLUMNS * rows)};
  printf("{\"ms\": [");
  for (int k = 0; k < runs; k++) {
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    run(&r, every);
    clock_gettime(CLOCK_MONOTONIC, &b);
    printf("%s%.4f", k ? ", " : "", (b.tv_sec - a.tv_sec) * 1e3 + (b.tv_nsec - a.tv_nsec) * 1e-6);
  }
  printf("], \"steps\": %ld, \"rows\": %ld, \"diverged\": %s, \"max_abs_e\": %.17g, "
         "\"max_abs_e_after_0_5s\": %.17g, \"max_abs_u\": %.17g, \"max_abs_sigma\": %.17g, "
         "\"max_k_s\": %.17g, \"control_energy\": %.17g, \"rms_e\": %.17g}\n",
         r.steps, r.rows, r.diverged ? "true" : "false", r.max_abs_e, r.max_abs_e_after,
         r.max_abs_u, r.max_abs_sigma, r.max_k_s, r.energy, sqrt(r.sum_e2 / r.rows));
  free(r.trace);
  return 0;
}

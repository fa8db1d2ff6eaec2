/*
 * bench_model.c -- the cost of the model where the simulator feels it:
 * one sample of resp_grid, one full update (every readout plus the r and
 * Ay step responses at 2501 samples over 2.5 s), and the Figure 8 sweep
 * (three laws by 400 steer angles at 25 m/s, each with t90 of r and Ay),
 * a 4 s lane change driven over 6 s with its path and metrics, the
 * model's side of a 60-speed root locus with its plot (the poles at every
 * speed, u_char and u_crit with the poles there), one run of the ISO
 * 3888-1 course by the preview driver and a --fastest search on it.
 * Each figure is the median of repeated runs timed with clock_gettime on
 * the thread's CPU clock.
 */

#define _POSIX_C_SOURCE 200112L

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "model/model.h"

#define DEG	MDL_DEG
#define NS	2501
#define REPS	41
#define DRIVE_N	400	/* room for the samples of the lane change (301, more with a delay) */

static double sink;	/* keeps the work observable */

/* The laws timed, by name. */
static const char *lawnames[] = { "front", "zs", "honda", "phase",
			    "const+delay+lag+kr" };
static const enum law_kind lawkinds[] = { LAW_FRONT, LAW_ZS, LAW_HONDA,
				    LAW_PHASE, LAW_CONST };

/*
 * The law lawnames[k] names; the last is the constant ratio 0.3 with a
 * 0.05 s delay, a 0.1 s lag and yaw-rate feedback kr = 0.05.
 */
static void
bench_law(struct law *l, int k)
{
	law_init(l, lawkinds[k]);
	if (lawkinds[k] == LAW_CONST) {
		l->k = 0.3;
		l->delay = 0.05;
		l->lag = 0.1;
		l->kr = 0.05;
	}
}

/*
 * Seconds of this thread's CPU time: the work done, whatever else the
 * machine runs meanwhile (a shared machine would otherwise count the
 * time its other work holds the core).
 */
static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (ts.tv_sec + ts.tv_nsec * 1e-9);
}

/* For qsort. */
static int
cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return ((x > y) - (x < y));
}

/* The median of n times. */
static double
median(double *t, int n)
{
	qsort(t, n, sizeof(*t), cmp);
	return (t[n / 2]);
}

/* One full update: the readouts and the two plotted responses. */
static void
full_update(const struct veh_params *v, const struct law *l, double u,
    double df, double *r, double *ay)
{
	struct mdl_readouts ro;
	struct resp rp;
	const char *why;

	if (mdl_update(v, l, u, df, &ro, &why) == -1 ||
	    resp_init(&rp, v, l, u, df, &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	resp_grid(&rp, 2.5 / (NS - 1), NS, NULL, r, ay);
	sink += ro.t90_r.value + r[NS - 1] + ay[NS - 1];
}

/* The Figure 8 sweep: 3 laws x 400 df, t90 of r and Ay each. */
static void
fig8(const struct veh_params *v)
{
	static const enum law_kind kinds[3] = { LAW_FRONT, LAW_ZS,
					    LAW_HONDA };
	struct law l;
	struct resp rp;
	struct resp_metrics mr, ma;
	const char *why;
	double df;
	int i, j;

	for (i = 0; i < 3; i++) {
		law_init(&l, kinds[i]);
		for (j = 0; j < 400; j++) {
			df = (0.1 + (4 - 0.1) * j / 399) * DEG;
			if (resp_init(&rp, v, &l, 25, df, &why) == -1 ||
			    resp_metrics(&rp, RESP_R, &mr, &why) == -1 ||
			    resp_metrics(&rp, RESP_AY, &ma, &why) == -1) {
				fprintf(stderr, "bench: %s\n", why);
				exit(1);
			}
			sink += mr.t90.value + ma.t90.value;
		}
	}
}

/* One run of ISO 3888-1 at 16 m/s, Table 1 on the tyre given, no samples. */
static void
course_run(const struct veh_params *v, const struct tyre *ty)
{
	struct course c;
	struct driver d;
	struct law l;
	struct driver_metrics m;
	const char *why;

	law_init(&l, LAW_FRONT);
	driver_init(&d);
	if (course_init(&c, COURSE_3888_1, COURSE_CENTRE, v, COURSE_W_DEF,
	    &why) == -1 || driver_run(&c, &d, v, ty, &l, 16, 1, NULL, NULL,
	    &m, &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	sink += m.df_peak;
}

/* The fastest clean speed on ISO 3888-1 from 10 m/s, front steer. */
static void
course_fastest(const struct veh_params *v, const struct tyre *ty)
{
	struct course c;
	struct driver d;
	struct law l;
	struct driver_fastest f;
	const char *why;

	law_init(&l, LAW_FRONT);
	driver_init(&d);
	if (course_init(&c, COURSE_3888_1, COURSE_CENTRE, v, COURSE_W_DEF,
	    &why) == -1 || driver_fastest(&c, &d, v, ty, &l, 10, 60, NULL,
	    NULL, &f, &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	sink += f.u;
}

/* A 4 s lane change over 6 s at 0.02 s: every output, the path, the metrics. */
static void
lane_change(const struct veh_params *v, const struct law *l)
{
	static double a[9][DRIVE_N];
	struct drive_man m = { DRIVE_LANE, 0, 0, 4, 0 };
	struct drive_out o = { DRIVE_N, a[0], a[1], a[2], a[3], a[4],
				    a[5], a[6], a[7], a[8] };
	struct drive_metrics met;
	const char *why;
	size_t n;

	if (drive_run(v, l, 25, DEG, &m, 6, 0.02, &o, &n, &met, &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	sink += met.y_end + met.beta_peak + a[8][n - 1];
}

/* The model's side of a 60-speed locus and its plot, as the locus command asks it. */
static void
locus60(const struct veh_params *v, const struct law *l)
{
	static struct mdl_poles p[60];
	struct mdl_poles pc, px;
	struct mdl_opt uc, ux;
	const char *why;

	if (mdl_locus(v, l, 1, 60, 60, p, &why) == -1 ||
	    mdl_uchar(v, l, DEG, &uc, &why) == -1 ||
	    mdl_ucrit(v, l, DEG, &ux, &why) == -1 ||
	    (uc.none == NULL && mdl_poles(v, l, uc.value, &pc, &why) == -1) ||
	    (ux.none == NULL && mdl_poles(v, l, ux.value, &px, &why) == -1)) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	sink += p[59].re[0] + uc.value + ux.value;
}

/*
 * The same on Fiala tyres at mu = 1 with 4 deg of steer (0.66 g at the
 * peak, well into the non-linear range): the error-controlled
 * integration, its path and peaks.
 */
static void
lane_change_fiala(const struct veh_params *v, const struct law *l)
{
	static double a[9][DRIVE_N];
	struct drive_man m = { DRIVE_LANE, 0, 0, 4, 0 };
	struct drive_out o = { DRIVE_N, a[0], a[1], a[2], a[3], a[4],
				    a[5], a[6], a[7], a[8] };
	struct drive_metrics met;
	struct tyre ty;
	const char *why;
	size_t n;

	tyre_init(&ty);
	ty.kind = TYRE_FIALA;
	if (drive_run_tyre(v, &ty, l, 25, 4 * DEG, &m, 6, 0.02, &o, &n, &met,
	    &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		exit(1);
	}
	sink += met.y_end + met.beta_peak + a[8][n - 1];
}

int
main(void)
{
	static double r[NS], ay[NS], beta[NS];
	static const int lane[] = { 0, 1, 4 };	/* lawnames[] driven */
	const struct veh_preset *p;
	struct law l;
	struct resp rp;
	struct tyre ty;
	const char *why;
	double t[REPS], t0;
	int i, j, k, inner;

	p = veh_preset_find("table1");
	law_init(&l, LAW_FRONT);
	if (resp_init(&rp, &p->p, &l, 25, DEG, &why) == -1) {
		fprintf(stderr, "bench: %s\n", why);
		return (1);
	}

	inner = 200;
	for (i = 0; i < REPS; i++) {
		t0 = now();
		for (j = 0; j < inner; j++)
			resp_grid(&rp, 0.001, NS, beta, r, ay);
		t[i] = (now() - t0) / inner / NS;
		sink += r[NS - 1];
	}
	printf("resp_grid (beta, r, Ay):       %8.2f ns per sample\n",
	    median(t, REPS) * 1e9);

	for (k = 0; k < 5; k++) {
		bench_law(&l, k);
		inner = 200;
		for (i = 0; i < REPS; i++) {
			t0 = now();
			for (j = 0; j < inner; j++)
				full_update(&p->p, &l, 25, DEG, r, ay);
			t[i] = (now() - t0) / inner;
		}
		/* The target is the paper's laws'; the fifth goes beyond. */
		printf("full update, %-18s %8.2f us (%s)\n", lawnames[k],
		    median(t, REPS) * 1e6, k < 4 ? "target < 20 us" :
		    "beyond the paper: no target");
	}

	for (k = 0; k < 3; k++) {
		bench_law(&l, lane[k]);
		inner = 200;
		for (i = 0; i < REPS; i++) {
			t0 = now();
			for (j = 0; j < inner; j++)
				lane_change(&p->p, &l);
			t[i] = (now() - t0) / inner;
		}
		printf("lane change 4 s, %-14s %8.2f us (target < 50 us)\n",
		    lawnames[lane[k]], median(t, REPS) * 1e6);
	}
	law_init(&l, LAW_HONDA);
	for (i = 0; i < 11; i++) {
		t0 = now();
		lane_change(&p->p, &l);
		t[i] = now() - t0;
	}
	printf("lane change 4 s, honda:        %8.2f us (quadrature)\n",
	    median(t, 11) * 1e6);

	for (k = 0; k < 5; k += 4) {
		bench_law(&l, k);
		inner = 200;
		for (i = 0; i < REPS; i++) {
			t0 = now();
			for (j = 0; j < inner; j++)
				locus60(&p->p, &l);
			t[i] = (now() - t0) / inner;
		}
		printf("locus, 60 speeds, %-13s %8.2f us (target well under 1 ms)\n",
		    lawnames[k], median(t, REPS) * 1e6);
	}

	law_init(&l, LAW_FRONT);
	for (i = 0; i < REPS; i++) {
		t0 = now();
		for (j = 0; j < 20; j++)
			lane_change_fiala(&p->p, &l);
		t[i] = (now() - t0) / 20;
	}
	printf("lane change 4 s, Fiala tyres:  %8.2f us (target < 1 ms)\n",
	    median(t, REPS) * 1e6);

	tyre_init(&ty);
	for (k = 0; k < 2; k++) {
		if (k == 1) {
			ty.kind = TYRE_FIALA;
			ty.mu_f = ty.mu_r = 1;
		}
		for (i = 0; i < 11; i++) {
			t0 = now();
			course_run(&p->p, &ty);
			t[i] = now() - t0;
		}
		printf("ISO 3888-1 run, %-6s tyres:  %8.2f us (target < 1 ms)\n",
		    k == 0 ? "linear" : "Fiala", median(t, 11) * 1e6);
		for (i = 0; i < 5; i++) {
			t0 = now();
			course_fastest(&p->p, &ty);
			t[i] = now() - t0;
		}
		printf("ISO 3888-1 --fastest, %-6s: %8.2f ms (target < 200 ms)\n",
		    k == 0 ? "linear" : "Fiala", median(t, 5) * 1e3);
	}

	for (i = 0; i < 11; i++) {
		t0 = now();
		fig8(&p->p);
		t[i] = now() - t0;
	}
	printf("Figure 8 sweep (3 x 400):      %8.2f ms (target < 20 ms)\n",
	    median(t, 11) * 1e3);
	return (sink == 12345.678 ? 2 : 0);
}

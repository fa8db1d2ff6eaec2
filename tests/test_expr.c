/*
 * test_expr.c -- the lesson expression language on its own: each
 * comparison at the edge where it turns (equal operands, a difference
 * exactly the tolerance), "within N" and "within N%" and which side a
 * percentage is of, the precedence of the operators, the units a value
 * is shown in, the built-in names and the functions against the model's
 * own numbers, and every error a lesson writer can meet, with its
 * message.  It links the parser (lesson-expr.c), the names and
 * functions (lesson-func.c) and the evaluator (lesson-eval.c) with the
 * session, as the player does.
 */

#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/model.h"
#include "tests/tap.h"
#include "tui/lawtext.h"
#include "tui/lesson/lesson-int.h"
#include "tui/session.h"

static struct session sess;
static struct lesson les;

/* Give the lesson a let: variable x (set to value when set). */
static void
let(const char *name, int set, double value)
{
	les.var = realloc(les.var, (size_t)(les.nvars + 1) * sizeof *les.var);
	if (les.var == NULL)
		abort();
	memset(&les.var[les.nvars], 0, sizeof les.var[les.nvars]);
	les.var[les.nvars].name = strdup(name);
	les.var[les.nvars].set = set;
	les.var[les.nvars].value = value;
	les.var[les.nvars].unit = "";
	les.nvars++;
}

/*
 * Parse text (a condition when cond) and evaluate it: 0 with *v, -1
 * when it does not parse, -2 when it does not evaluate; the message
 * in why (static, "" when none).
 */
static int
run(const char *text, int cond, double *v, const char **why)
{
	static char msg[512];
	struct evalctx c;
	struct node *n;
	char *cause = NULL;
	int rv = 0;

	*v = NAN;
	msg[0] = '\0';
	*why = msg;
	if ((n = expr_parse(&les, text, cond, &cause)) == NULL) {
		snprintf(msg, sizeof msg, "%s", cause != NULL ? cause : "?");
		free(cause);
		return (-1);
	}
	memset(&c, 0, sizeof c);
	c.l = &les;
	c.s = &sess;
	if (expr_eval(&c, n, v) != 0) {
		snprintf(msg, sizeof msg, "%s", c.cause != NULL ? c.cause :
		    "?");
		rv = -2;
	}
	free(c.cause);
	expr_free(n);
	return (rv);
}

/* text evaluates to want exactly. */
static void
is(const char *text, double want)
{
	const char *why;
	double v;
	int rv = run(text, 0, &v, &why);

	if (!tap_ok(rv == 0 && v == want, "%s = %.17g", text, want))
		printf("#   got %.17g (%d: %s)\n", v, rv, why);
}

/* text evaluates to want within rel. */
static void
near(const char *text, double want, double rel)
{
	const char *why;
	double v;
	int rv = run(text, 0, &v, &why);

	if (rv != 0)
		printf("#   %s: %s\n", text, why);
	tap_rel(v, want, rel, "%s = %.10g", text, want);
}

/* Condition text holds (want 1) or does not (want 0). */
static void
holds(const char *text, int want)
{
	const char *why;
	double v;
	int rv = run(text, 1, &v, &why);

	if (!tap_ok(rv == 0 && v == want, "%s is %s", text,
	    want ? "true" : "false"))
		printf("#   got %g (%d: %s)\n", v, rv, why);
}

/* text (a condition when cond) fails as rv says, saying want. */
static void
fails(const char *text, int cond, int want_rv, const char *want)
{
	const char *why;
	double v;
	int rv = run(text, cond, &v, &why);

	if (!tap_ok(rv == want_rv && strstr(why, want) != NULL,
	    "%s is refused %s: %s", text, want_rv == -1 ? "as it is parsed" :
	    "as it is evaluated", want))
		printf("#   got %d: \"%s\"\n", rv, why);
}

/* The unit text is shown in. */
static void
unit_is(const char *text, const char *want)
{
	struct node *n;
	char *cause = NULL;
	const char *u = "(no parse)";

	if ((n = expr_parse(&les, text, 0, &cause)) != NULL)
		u = expr_unit(&les, n);
	if (!tap_ok(n != NULL && strcmp(u, want) == 0, "%s is shown in \"%s\"",
	    text, want))
		printf("#   got \"%s\" %s\n", u, cause != NULL ? cause : "");
	free(cause);
	expr_free(n);
}

/* The comparison operators, each at the edge where it turns. */
static void
test_compare(void)
{
	holds("1 < 1", 0);
	holds("1 < 1.5", 1);
	holds("1.5 < 1", 0);
	holds("-1 < 0", 1);
	holds("1 <= 1", 1);
	holds("1.5 <= 1", 0);
	holds("1 <= 1.5", 1);
	holds("1 > 1", 0);
	holds("1.5 > 1", 1);
	holds("1 > 1.5", 0);
	holds("1 >= 1", 1);
	holds("1 >= 1.5", 0);
	holds("1.5 >= 1", 1);
	/* A difference of 1 ulp is a difference. */
	holds("1 < 1 + 2^-52", 1);
	holds("1 + 2^-52 <= 1", 0);
}

/* within N: the difference may be N, not more; != is its negation. */
static void
test_within(void)
{
	holds("1 == 1 within 0", 1);
	holds("1 == 1.5 within 0", 0);
	holds("1 == 1.5 within 0.5", 1);
	holds("1.5 == 1 within 0.5", 1);
	holds("1 == 1.5 within 0.25", 0);
	holds("1 == 0.5 within 0.5", 1);
	holds("1 == 0.25 within 0.5", 0);
	holds("1 != 1.5 within 0.5", 0);
	holds("1 != 1.5 within 0.25", 1);
	holds("1 != 1 within 0", 0);
	holds("-3 == -2.5 within 0.5", 1);
	holds("-3 == -2.5 within 0.25", 0);
	/* A tolerance is an expression too. */
	holds("1 == 1.5 within 1/2", 1);
	holds("1 == 1.5 within 1/4", 0);
	/* "withinx" is not the keyword: the condition ends at "within". */
	fails("1 == 1 withinx 1", 1, -1, "need a tolerance");
}

/* within N%: a percentage of the right-hand side. */
static void
test_within_percent(void)
{
	holds("150 == 100 within 50%", 1);
	holds("151 == 100 within 50%", 0);
	holds("50 == 100 within 50%", 1);
	holds("49 == 100 within 50%", 0);
	/* Of the right side, not the left: 25 is 20% of 125 but 25% of 100. */
	holds("100 == 125 within 20%", 1);
	holds("125 == 100 within 20%", 0);
	holds("125 == 100 within 25%", 1);
	holds("-125 == -100 within 25%", 1);
	holds("-126 == -100 within 25%", 0);
	holds("125 != 100 within 20%", 1);
	holds("125 != 100 within 25%", 0);
	/* A relative tolerance of zero allows only equality. */
	holds("100 == 100 within 0%", 1);
	holds("100.5 == 100 within 0%", 0);
	/* "%" binds to the tolerance, after its whole expression. */
	holds("104 == 100 within 2 * 2%", 1);
	holds("105 == 100 within 2 * 2%", 0);
}

/* Arithmetic: precedence, associativity, the unary signs. */
static void
test_arith(void)
{
	is("2 + 3 * 4", 14);
	is("(2 + 3) * 4", 20);
	is("10 - 4 - 3", 3);
	is("64 / 4 / 2", 8);
	is("2 ^ 3 ^ 2", 512);
	is("(2 ^ 3) ^ 2", 64);
	is("-2 ^ 2", -4);
	is("2 ^ -1", 0.5);
	is("2 * -3", -6);
	is("- -3", 3);
	is("+3", 3);
	is("1e3", 1000);
	is("2.5e-1", 0.25);
	is("  7  ", 7);
	is("2*3+4*5", 26);
	is("1 - 2 * 3 ^ 2", -17);
}

/* and binds tighter than or; both take comparisons. */
static void
test_logic(void)
{
	holds("1 < 2 and 2 < 3", 1);
	holds("1 < 2 and 3 < 2", 0);
	holds("3 < 2 or 1 < 2", 1);
	holds("3 < 2 or 2 < 1", 0);
	/* a or b and c is a or (b and c). */
	holds("1 < 2 or 1 > 2 and 0 > 1", 1);
	holds("1 > 2 and 0 > 1 or 1 < 2", 1);
	holds("1 > 2 or 1 < 2 and 0 > 1", 0);
	holds("1 == 1.25 within 0.5 and 2 > 1", 1);
}

/* Names: let: values, the built-ins, parameters and readouts in SI. */
static void
test_names(void)
{
	struct mdl_readouts ro;
	const char *why;
	char buf[128];

	is("x", 2);
	is("x * x + 1", 5);
	is("g", MDL_G);
	is("pi", MDL_PI);
	is("deg", MDL_PI / 180);
	is("30 * deg", 30 * (MDL_PI / 180));
	is("W", sess.W);	/* the width, as set W names it */
	is("M * g", sess.veh.M * MDL_G);
	is("u", sess.u);
	is("df", sess.df);
	is("M", sess.veh.M);
	is("Caf", sess.veh.Caf);
	if (mdl_update(&sess.veh, &sess.law, sess.u, sess.df, &ro, &why) != 0)
		tap_ok(0, "mdl_update: %s", why);
	near("K", ro.K, 1e-15);
	near("Q", ro.Q, 1e-15);
	near("k_L", ro.kL, 1e-15);
	near("kL", ro.kL, 1e-15);
	near("tstar", ro.tstar.value, 1e-15);
	near("t_star", ro.tstar.value, 1e-15);
	near("r_ss", ro.r_ss.value, 1e-15);
	near("u_char", ro.uchar.value, 1e-15);
	if (ro.ucrit.none != NULL)
		fails("u_crit", 0, -2, "u_crit does not exist here");
	else
		near("u_crit", ro.ucrit.value, 1e-15);
	snprintf(buf, sizeof buf, "K * g / deg");
	near(buf, ro.K * MDL_G / (MDL_PI / 180), 1e-15);
}

/* Under a law whose ratio changes with the steer, k and k_L differ. */
static void
test_names_steer_law(void)
{
	struct mdl_readouts ro;
	char *argv[] = { (char *)(uintptr_t)"honda" }, *cause = NULL;
	const char *why;
	double k, kL;

	if (lawtext_parse(1, argv, &sess.law, &cause) != 0) {
		tap_ok(0, "law honda: %s", cause);
		free(cause);
		return;
	}
	sess.df = 5 * MDL_PI / 180;
	session_update(&sess);
	mdl_update(&sess.veh, &sess.law, sess.u, sess.df, &ro, &why);
	tap_ok(ro.k != ro.kL, "under honda at 5 deg k (%g) and k_L (%g) differ",
	    ro.k, ro.kL);
	near("k", ro.k, 1e-15);
	near("k_L", ro.kL, 1e-15);
	near("kL", ro.kL, 1e-15);
	law_ratio(&sess.law, &sess.veh, sess.u, 0.1, &k, &kL, &why);
	is("k_at(u, 0.1)", k);
	is("kL_at(u, 0.1)", kL);
	session_init(&sess);
	session_update(&sess);
}

/* The functions give the model's own numbers, arguments in order. */
static void
test_functions(void)
{
	struct vtest_result vr;
	struct freq_point fp;
	struct mdl_readouts ro;
	struct resp rp;
	const char *why;
	double r, ay, beta, dr, dbeta, k, kL;

	is("abs(-2.5)", 2.5);
	is("sqrt(16)", 4);
	is("exp(0)", 1);
	is("log(1)", 0);
	is("atan2(1, 0)", MDL_PI / 2);
	is("atan2(0, 1)", 0);
	is("min(3, 1, 2)", 1);
	is("max(3, 1, 2)", 3);
	is("min(-1, -2)", -2);
	is("max(5)", 5);
	is("min(2, 1, 4, 3)", 1);

	resp_init(&rp, &sess.veh, &sess.law, sess.u, sess.df, &why);
	resp_at(&rp, 1, &beta, &r, &ay);
	resp_rate_at(&rp, 1, &dbeta, &dr);
	is("r_at(1)", r);
	resp_at(&rp, 0, NULL, &r, NULL);
	is("r_at(0)", r);
	resp_at(&rp, 1, NULL, &r, NULL);
	is("Ay_at(1)", ay);
	is("beta_at(1)", beta);
	is("rdot_at(1)", dr);
	is("betadot_at(1)", dbeta);
	resp_init(&rp, &sess.veh, &sess.law, 20, sess.df, &why);
	resp_at(&rp, 0.5, NULL, &r, NULL);
	is("r_at(0.5, 20)", r);
	resp_init(&rp, &sess.veh, &sess.law, 20, 0.02, &why);
	resp_at(&rp, 0.5, NULL, &r, NULL);
	is("r_at(0.5, 20, 0.02)", r);

	mdl_update(&sess.veh, &sess.law, 25, sess.df, &ro, &why);
	is("eig_re(1, 25)", ro.eig_re[0]);
	is("eig_re(2, 25)", ro.eig_re[1]);
	is("eig_im(1, 25)", ro.eig_im[0]);
	is("t90r_at(25)", ro.t90_r.value);
	is("tstar_at(25)", ro.tstar.value);

	law_ratio(&sess.law, &sess.veh, 25, sess.df, &k, &kL, &why);
	is("k_at(25)", k);
	is("kL_at(25)", kL);

	freq_at(&sess.veh, &sess.law, sess.u, sess.df, 1.5, &fp, &why);
	is("rgain(1.5)", fp.r_gain);
	is("rphase(1.5)", fp.r_phase);
	is("aygain(1.5)", fp.ay_gain);
	is("betaphase(1.5)", fp.beta_phase);

	vtest_run(&sess.veh, &sess.law, VTEST_SPEED, 20, 11, 0.5, &vr, &why);
	is("speedtest(20)", vr.slope_df);
	is("speedtest_K(20)", vr.K_fit);

	/* solve() finds the root by bisection, to the last digits. */
	near("solve(z, 0, 2, z^2 - 2)", sqrt(2), 1e-12);
	near("solve(z, 0, 1, cos(z) - z)", 0.7390851332151607, 1e-12);
	is("solve(z, 0, 4, z - 2)", 2);
	near("solve(z, -1, 1, solve(w, 0, 3, w - z - 1) - 1.5)", 0.5, 1e-12);

	/* exists() says whether the readout is there in this state. */
	mdl_update(&sess.veh, &sess.law, sess.u, sess.df, &ro, &why);
	is("exists(u_crit)", ro.ucrit.none == NULL);
	is("exists(K)", 1);
}

/* Units: a value is shown in the unit of what it measures. */
static void
test_units(void)
{
	const struct unit *u;

	unit_is("r_at(1)", "deg/s");
	unit_is("r_at(1) + r_at(2)", "deg/s");
	unit_is("r_at(1) - r_at(2)", "deg/s");
	/* A bare number may be SI of anything: 1000*r/u is no rate. */
	unit_is("r_at(1) * 2", "");
	unit_is("2 * r_at(1)", "");
	unit_is("r_at(1) / 2", "");
	unit_is("-r_at(1)", "deg/s");
	unit_is("r_at(1) * r_at(2)", "");	/* rad^2/s^2: none of the table */
	unit_is("2 / r_at(1)", "");	/* 2 may be a time in SI: no guess */
	unit_is("Ay_at(1)", "g");
	unit_is("K", "deg/g");
	unit_is("u", "m/s");
	unit_is("df", "deg");
	unit_is("t90r_at()", "s");
	unit_is("speedtest(20)", "deg/g");
	unit_is("abs(r_at(1))", "deg/s");	/* |x| is in the unit of x */
	unit_is("max(K, 0)", "deg/g");
	unit_is("2", "");

	u = lesson_unit("deg/s");
	tap_ok(u != NULL && fabs(u->si - MDL_PI / 180) < 1e-18,
	    "deg/s is a unit of pi/180 rad/s");
	u = lesson_unit("km/h");
	tap_ok(u != NULL && fabs(u->si - 1 / 3.6) < 1e-15,
	    "km/h is a unit of 1/3.6 m/s");
	tap_ok(lesson_unit("furlong") == NULL, "furlong is not a unit");
	tap_ok(lesson_unit("DEG") == NULL, "units are case-sensitive");
}

/*
 * The dimension of an expression, by unit arithmetic: units after
 * numbers, what may be added and compared, and the unit a value is
 * shown in when the lesson names none.
 */
static void
test_dims(void)
{
	struct dim d;

	/* Numbers with units are SI inside. */
	is("145 m", 145);
	near("90 km/h", 25, 1e-15);
	near("4 deg/g", 4 * MDL_PI / 180, 1e-15);
	near("0.3 deg/kN", 0.3 * MDL_PI / 180 / 1000, 1e-15);
	near("2 kN + 500 N", 2500, 1e-15);
	near("1 km - 1 m", 999, 1e-15);
	near("3 kg m^2", 3, 1e-15);
	holds("90 km/h == 25 within 1e-9", 1);
	holds("K == K / deg * 1 deg/g within 1e-9%", 1);
	holds("u == 90 km/h within 0.1 m/s", 1);
	holds("u == 80 km/h within 0.1 m/s", 0);
	holds("u > 0 m/s and R < 10 km", 1);
	/* K is in rad/g: it adds to g L/u^2, a plain number. */
	holds("K + g*L/u^2 > 0", 1);
	holds("K == 4*deg within 100%", 1);

	/* A comparison or sum of two dimensions is refused, naming both. */
	fails("K == 4 m within 1%", 1, -1,
	    "K == 4 m: K is a gradient (deg/g), 4 m is a length");
	fails("L + 2 s", 0, -1, "L + 2 s: L is a length (m), 2 s is a time");
	fails("r_at(1) + Ay_at(1)", 0, -1, "r_at(1) is a rate (deg/s), "
	    "Ay_at(1) is an acceleration (g)");
	fails("u == 25 within 1 s", 1, -1, "1 s is a time");
	fails("max(u, 1 m)", 0, -1, "u is a speed (m/s), 1 m is a length");
	fails("1/R > 1 deg/s", 1, -1, "1/R is a curvature (1/km), 1 deg/s is a "
	    "rate");
	fails("solve(z, 0 m, 1 s, z)", 0, -1, "0 m is a length");
	fails("2 m^2", 0, -1, "a power of a unit is not a unit here");
	fails("4deg", 0, -1, "a unit goes after a blank");
	fails("4 furlong", 0, -1, "unexpected 'f'");
	/* A bare number in a product may be a quantity in SI: no refusal. */
	holds("M*a*25^2/(Car_eff*L) - b > -1000", 1);

	unit_is("145 m", "m");
	unit_is("90 km/h", "km/h");
	unit_is("4 deg/g", "deg/g");
	unit_is("0.3 deg/kN", "deg/kN");
	unit_is("1/R", "1/km");		/* never deg/s */
	unit_is("r_at(60)/u", "1/km");	/* a radian per metre is 1/m */
	unit_is("u/r_at(60)", "m");	/* a metre per radian is a radius */
	unit_is("L/df", "m");
	unit_is("Ay_ss/df", "");	/* but a gain per radian is no g */
	unit_is("1000*r_at(60)/u", "");	/* 1000 may be 1/km: no guess */
	unit_is("K + g*L/u^2", "deg/g");
	unit_is("g*L/u^2", "");
	unit_is("K/deg", "");
	unit_is("wn", "rad/s");
	unit_is("eig_re(1)", "1/s");
	unit_is("u^2/R", "g");
	unit_is("sqrt(g*L/K)", "m/s");
	unit_is("Caf*Cf", "");
	unit_is("Cf", "rad/N");
	unit_is("Cf + 0.1 deg/kN", "rad/N");
	unit_is("0.1 deg/kN + Cf", "deg/kN");
	unit_is("Wf/Caf_eff", "deg");
	unit_is("atan2(1, 2)", "deg");
	unit_is("x", "");	/* a let: of no known dimension */

	/* The arithmetic itself. */
	d = dim_of_name("deg/g");
	tap_ok(d.kind == DIM_KNOWN && d.e[DIM_RAD] == 1 && d.e[DIM_PERG] == -1 &&
	    d.e[DIM_KG] == 0 && d.e[DIM_M] == 0 && d.e[DIM_S] == 0,
	    "deg/g is rad per g: a pure number to SI");
	d = dim_of_name("N/rad");
	tap_ok(d.e[DIM_KG] == 1 && d.e[DIM_M] == 1 && d.e[DIM_S] == -2 &&
	    d.e[DIM_RAD] == -1, "N/rad is kg m s^-2 per radian");
	d = dim_of_name("1/s");
	tap_ok(d.e[DIM_S] == -1 && d.e[DIM_RAD] == 0 &&
	    strcmp(dim_unit(&d), "1/s") == 0, "1/s carries no radian");
	d = dim_of_name("deg/s");
	{
		struct dim e = dim_of_name("1/km"), f = dim_of_name("Hz");

		tap_ok(!dim_agree(&d, &e), "a rate and a curvature disagree");
		tap_ok(dim_agree(&d, &f), "a rate and a frequency agree");
	}
	tap_ok(strcmp(dim_unit(&d), "deg/s") == 0, "rad/s is shown in deg/s");
	d = dim_of_name("");
	tap_ok(strcmp(dim_unit(&d), "") == 0, "a pure number has no unit");
}

/* Every error a lesson writer can meet, with what it says. */
static void
test_errors(void)
{
	char deep[256], work[1024];
	const char *why;
	double v;
	int i, n, rv;

	/* Parsing. */
	fails("", 0, -1, "ends too soon");
	fails("1 +", 0, -1, "ends too soon");
	fails("(1 + 2", 0, -1, "expected ')'");
	fails("1 + 2)", 0, -1, "unexpected ')'");
	fails("1 $ 2", 0, -1, "unexpected '$'");
	fails("1x", 0, -1, "junk after a number");
	fails("1.5.2", 0, -1, "junk after a number");
	fails("nosuch + 1", 0, -1, "unknown name nosuch");
	fails("1 + nosuch", 0, -1, "at column 5");
	fails("nosuch(1)", 0, -1, "unknown function nosuch");
	fails("sqrt + 1", 0, -1, "sqrt is a function");
	fails("sqrt(1, 2)", 0, -1, "wrong number of arguments: sqrt(x)");
	fails("atan2(1)", 0, -1, "wrong number of arguments: atan2(y, x)");
	fails("r_at()", 0, -1, "wrong number of arguments");
	fails("r_at(1, 2, 3, 4)", 0, -1, "wrong number of arguments");
	fails("min(1, 2, 3, 4, 5)", 0, -1, "too many arguments");
	fails("sqrt(1 2)", 0, -1, "expected ')' or ','");
	fails("1 == 1", 1, -1, "need a tolerance");
	fails("1 != 2", 1, -1, "need a tolerance");
	fails("1 < 2 within 1", 1, -1, "within goes with == or != only");
	fails("1 + 2", 1, -1, "expected a comparison");
	fails("1 < 2", 0, -1, "unexpected '<'");
	fails("1 = 1 within 1", 1, -1, "expected a comparison");
	fails("1 < 2 and", 1, -1, "ends too soon");
	fails("exists(nosuch)", 0, -1, "exists(NAME)");
	fails("solve(u, 0, 1, u)", 0, -1, "pick a new name");
	fails("solve(x, 0, 1, x)", 0, -1, "pick a new name");
	fails("solve(z, 0, 1)", 0, -1, "expected ','");
	fails("solve(1, 0, 1, 1)", 0, -1, "the first argument is a name");
	fails("solve(a, 0, 1, solve(b, 0, 1, solve(c, 0, 1, c)))", 0, -1,
	    "pick a new name");
	for (i = 0; i < 70; i++)
		deep[i] = '(';
	deep[i++] = '1';
	deep[i] = '\0';
	fails(deep, 0, -1, "nested too deeply");

	/* Evaluating. */
	fails("1 / 0", 0, -2, "division by zero");
	fails("1 / (x - 2)", 0, -2, "division by zero");
	fails("10 ^ 400", 0, -2, "result out of range");
	fails("sqrt(-1)", 0, -2, "sqrt: result out of range");
	fails("log(0)", 0, -2, "log: result out of range");
	fails("exp(1000)", 0, -2, "exp: result out of range");
	fails("y + 1", 0, -2, "y has no value yet");
	fails("solve(z, 1, 1, z)", 0, -2, "need LO < HI");
	fails("solve(z, 2, 1, z)", 0, -2, "need LO < HI");
	fails("solve(z, 1, 2, z)", 0, -2, "no sign change");
	fails("r_at(-1)", 0, -2, "the time must be >= 0 s");
	fails("r_at(1, 0)", 0, -2, "r_at:");
	fails("rgain(0)", 0, -2, "the frequency must be > 0 Hz");
	fails("eig_re(3)", 0, -2, "the first argument is 1 or 2");
	fails("x_end", 0, -2, "no drive yet");
	fails("1 == 2 within 1/0", 1, -2, "division by zero");
	/*
	 * A step's expressions are bounded: a solve() inside a solve()
	 * evaluates its expression some 2500 times, and 40 calls in it
	 * are 40 * 33 terms each time.
	 */
	for (n = 40; n >= 4; n -= 36) {
		snprintf(work, sizeof work, "solve(z, 0, 1, solve(w, 0, 1, "
		    "w - 0.3 * z");
		for (i = 0; i < n; i++)
			strcat(work, " + 0 * abs(1)");
		strcat(work, ") - 0.1)");
		rv = run(work, 0, &v, &why);
		if (n == 40)
			tap_ok(rv == -2 && strstr(why, "too much work") != NULL,
			    "two solve()s of %d calls are too much work", n);
		else
			tap_ok(rv == 0 && fabs(v - 1.0 / 3) < 1e-12,
			    "two solve()s of %d calls are not", n);
		if (rv != (n == 40 ? -2 : 0))
			printf("#   got %d %.17g: \"%s\"\n", rv, v, why);
	}
}

int
main(void)
{
	session_init(&sess);
	session_update(&sess);
	memset(&les, 0, sizeof les);
	let("x", 1, 2);
	let("y", 0, 0);

	test_compare();
	test_within();
	test_within_percent();
	test_arith();
	test_logic();
	test_names();
	test_names_steer_law();
	test_functions();
	test_units();
	test_dims();
	test_errors();
	return (tap_done());
}

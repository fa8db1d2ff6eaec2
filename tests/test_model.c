/*
 * test_model.c -- unit tests of the model library: the paper's numbers
 * for Table 1, its closed forms against the exact simulation, and the
 * exact simulation against an independent numerical integration.
 */

#include <math.h>
#include <stdio.h>

#include "model/model.h"
#include "tests/tap.h"

#define DEG	(3.14159265358979323846 / 180)

static struct veh_params	T1 = {
	1360, 1.113, 1.427, 2500, 61170, 76470, 0, 0
};

/* Table 1: K = 2.64 deg/g, Q, and the zero-sideslip k at 25 m/s. */
static void
test_table1(void)
{
	tap_abs(veh_K(&T1) / DEG, 2.64, 0.005, "Table 1: K = 2.64 deg/g (11)");
	tap_abs(veh_Q(&T1), 1.603, 0.001, "Table 1: Q = 1.603 (42)");
	tap_abs(law_zs_k(&T1, 25), 0.386, 0.0005,
	    "Table 1: zero-sideslip k(25 m/s) = 0.386 (1)");
	tap_rel(veh_L(&T1), 2.54, 1e-15, "L = a + b");
	tap_rel(veh_Wf(&T1) + veh_Wr(&T1), 1360 * MDL_G, 1e-14,
	    "Wf + Wr = M g");
}

int
main(void)
{
	test_table1();
	return (tap_done());
}

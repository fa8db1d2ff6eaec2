/*
 * fmt.h -- the one way numbers are shown.  show, the TUI panels, expect,
 * lessons and reports all format through here, so that a value reads the
 * same everywhere: at least four significant digits, no exponent for
 * ordinary magnitudes, never "-0", never "nan", and "none (reason)" where
 * a quantity does not exist.
 */

#ifndef STEERLAB_FMT_H
#define STEERLAB_FMT_H

#include <stddef.h>

#include "model/model.h"

struct buf;

#define FMT_NUMLEN	40	/* enough for any fmt_num() result */

/*
 * Format v with at least 4 significant digits into buf (FMT_NUMLEN
 * bytes), trailing zeros dropped: 1360, 61170, 0.3861, 25, 1.2e-05.
 * Integers up to 10^9 keep every digit; 0 is "0", never "-0".  A value
 * that is not finite gives "none".  Returns buf.
 */
const char *fmt_num(char *buf, double v);
/* The same with at least digits significant digits (1 to 17). */
const char *fmt_num_digits(char *buf, double v, int digits);
/*
 * v with the fewest significant digits, at most digits, that give it
 * back, without an exponent from 10^-9 to 10^15: what a person typed
 * reads as typed (60000, 0.0123, 4.2, 0.000015).
 */
const char *fmt_num_plain(char *buf, double v, int digits);
/*
 * An allocated "VALUE UNIT" (unit may be NULL or "" for none) or
 * "none (REASON)".
 */
char *fmt_value(double v, const char *unit);
/* The same to 4 significant digits with zeros kept (fmt_num_sig). */
char *fmt_value_sig(double v, const char *unit);
char *fmt_none(const char *reason);
/*
 * The one way text from a file or a person is shown: fmt_esc appends
 * to b at most max bytes (0: all) of the n of s, and returns how many it
 * took.  C0 and C1 controls, DEL, backslashes and bytes that are not
 * valid UTF-8 become \xHH (or \n, \t, \\), the bidi and invisible
 * format characters (U+200B-U+200F, U+2028-U+202E, U+2060-U+206F,
 * U+FEFF) \uHHHH; a newline too, so that one entry stays one line.
 * Valid UTF-8 stays as it is where the locale's character set is UTF-8,
 * and is escaped byte by byte elsewhere or with FMT_ESC_ASCII.
 * FMT_ESC_QUOTE writes '"' and '\\' as \x22 and \x5c, for text shown
 * between quotes.  fmt_escape is an allocated copy of n bytes of s
 * escaped, fmt_esc_str of all of s.
 */
#define FMT_ESC_ASCII	0x1
#define FMT_ESC_QUOTE	0x2
size_t fmt_esc(struct buf *b, const char *s, size_t n, size_t max,
	    int flags);
char *fmt_escape(const char *s, size_t n);
char *fmt_esc_str(const char *s);
/*
 * Check that s holds valid UTF-8 and no control characters (tab is
 * allowed) nor invisible or bidi ones.  Returns 0, or -1 with *cause allocated naming the bad byte
 * and its column.
 */
int fmt_check_text(const char *s, size_t n, char **cause);

#endif /* STEERLAB_FMT_H */

/*
 * fmt.c -- number formatting and safe echoing of what a person typed.
 */

#include "config.h"

#include <langinfo.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmt.h"
#include "util.h"

static char *fmt_join(const char *, const char *);

/*
 * Format v with at least digits significant digits; keep trailing zeros
 * (so that a computed 0.27 shows as 0.2700) unless trim is set.
 */
static const char *
fmt_format(char *buf, double v, int digits, int trim)
{
	char tmp[FMT_NUMLEN];
	int exp10, prec;
	size_t len;

	if (digits < 1)
		digits = 1;
	if (digits > 17)
		digits = 17;
	if (!isfinite(v)) {
		snprintf(buf, FMT_NUMLEN, "none");
		return (buf);
	}
	if (v == 0.0) {
		snprintf(buf, FMT_NUMLEN, "0");
		return (buf);
	}

	/*
	 * Keep every integer digit of a big number, up to 10^9: that needs
	 * the decimal exponent after rounding to digits places, which only
	 * a number near 10^digits or above can push to digits or more.
	 */
	prec = digits;
	if (fabs(v) >= 9 * pow(10, digits - 1)) {
		snprintf(tmp, sizeof tmp, "%.*e", digits - 1, v);
		exp10 = atoi(strchr(tmp, 'e') + 1);
		if (exp10 >= digits && exp10 < 9)
			prec = exp10 + 1;
	}
	snprintf(buf, FMT_NUMLEN, trim ? "%.*g" : "%#.*g", prec, v);
	len = strlen(buf);
	if (len > 0 && buf[len - 1] == '.')
		buf[len - 1] = '\0';
	if (strchr(buf, 'e') != NULL && !trim)
		snprintf(buf, FMT_NUMLEN, "%.*g", prec, v);
	if (strcmp(buf, "-0") == 0)
		snprintf(buf, FMT_NUMLEN, "0");
	return (buf);
}

/* Format v to digits significant digits, trailing zeros dropped. */
const char *
fmt_num_digits(char *buf, double v, int digits)
{
	return (fmt_format(buf, v, digits, 1));
}

/* The shortest plain form of v to at most digits significant digits. */
const char *
fmt_num_plain(char *buf, double v, int digits)
{
	char tmp[FMT_NUMLEN];
	int d, exp10;

	if (digits < 1)
		digits = 1;
	if (digits > 17)
		digits = 17;
	for (d = 1; d < digits; d++) {
		snprintf(tmp, sizeof tmp, "%.*e", d - 1, v);
		if (fabs(strtod(tmp, NULL) - v) <= 1e-12 * fabs(v))
			break;
	}
	fmt_format(buf, v, d, 1);
	if (!isfinite(v) || strchr(buf, 'e') == NULL || fabs(v) < 1e-9 ||
	    fabs(v) >= 1e15)
		return (buf);
	snprintf(tmp, sizeof tmp, "%.*e", d - 1, v);
	exp10 = atoi(strchr(tmp, 'e') + 1);
	snprintf(buf, FMT_NUMLEN, "%.*f", exp10 < 0 ? d - 1 - exp10 : 0, v);
	return (buf);
}

/*
 * Format v to digits significant digits with trailing zeros kept, for
 * computed readouts, so that 0.26998 shows as 0.2700 and 2.6405 as 2.640
 * (but 0 stays "0").
 */
static const char *
fmt_num_sig(char *buf, double v, int digits)
{
	return (fmt_format(buf, v, digits, 0));
}

/* Format v with four significant digits at least. */
const char *
fmt_num(char *buf, double v)
{
	return (fmt_num_digits(buf, v, 4));
}

/* "VALUE UNIT", allocated. */
char *
fmt_value(double v, const char *unit)
{
	char buf[FMT_NUMLEN];

	if (!isfinite(v))
		return (fmt_none("not a finite number"));
	fmt_num(buf, v);
	return (fmt_join(buf, unit));
}

/* "VALUE UNIT" to 4 significant digits with zeros kept, allocated. */
char *
fmt_value_sig(double v, const char *unit)
{
	char buf[FMT_NUMLEN];

	if (!isfinite(v))
		return (fmt_none("not a finite number"));
	fmt_num_sig(buf, v, 4);
	return (fmt_join(buf, unit));
}

/* Join a formatted number and a unit. */
static char *
fmt_join(const char *buf, const char *unit)
{
	char *s;

	if (unit == NULL || *unit == '\0')
		xasprintf(&s, "%s", buf);
	else
		xasprintf(&s, "%s %s", buf, unit);
	return (s);
}

/* "none (REASON)", allocated. */
char *
fmt_none(const char *reason)
{
	char *s;

	if (reason == NULL || *reason == '\0')
		xasprintf(&s, "none");
	else
		xasprintf(&s, "none (%s)", reason);
	return (s);
}

/*
 * Length of the valid UTF-8 sequence at s (at most n bytes), or 0; its
 * code point in *cp.
 */
static size_t
fmt_utf8_len(const unsigned char *s, size_t n, unsigned int *cp)
{
	size_t len, i;
	unsigned int c;

	*cp = s[0];
	if (s[0] < 0x80)
		return (1);
	if (s[0] >= 0xc2 && s[0] <= 0xdf) {
		len = 2;
		c = s[0] & 0x1f;
	} else if (s[0] >= 0xe0 && s[0] <= 0xef) {
		len = 3;
		c = s[0] & 0x0f;
	} else if (s[0] >= 0xf0 && s[0] <= 0xf4) {
		len = 4;
		c = s[0] & 0x07;
	} else
		return (0);
	if (len > n)
		return (0);
	for (i = 1; i < len; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return (0);
		c = (c << 6) | (s[i] & 0x3f);
	}
	/* Overlong forms, surrogates, and beyond U+10FFFF. */
	if ((len == 3 && c < 0x800) || (len == 4 && c < 0x10000) ||
	    (c >= 0xd800 && c <= 0xdfff) || c > 0x10ffff)
		return (0);
	/* C1 control characters count as invalid text here. */
	if (c >= 0x80 && c <= 0x9f)
		return (0);
	*cp = c;
	return (len);
}

/*
 * Is c a character a terminal shows as nothing or that turns the text
 * around: the bidi embeddings, overrides, isolates and marks, the
 * zero-width ones and the line and paragraph separators?
 */
static int
fmt_invisible(unsigned int c)
{
	return ((c >= 0x200b && c <= 0x200f) || (c >= 0x2028 && c <= 0x202e) ||
	    (c >= 0x2060 && c <= 0x206f) || c == 0xfeff);
}

/* Is the locale's character set UTF-8? */
static int
fmt_utf8_locale(void)
{
	const char *cs = nl_langinfo(CODESET);

	return (cs != NULL && (strcmp(cs, "UTF-8") == 0 ||
	    strcmp(cs, "utf8") == 0));
}

size_t
fmt_esc(struct buf *b, const char *s, size_t n, size_t max, int flags)
{
	static const char hex[] = "0123456789abcdef";
	const unsigned char *p = (const unsigned char *)s;
	size_t i, len;
	unsigned int c;
	char e[12];
	int utf8 = (flags & FMT_ESC_ASCII) == 0 && fmt_utf8_locale();

	if (max == 0 || max > n)
		max = n;
	for (i = 0; i < max; i += len) {
		len = fmt_utf8_len(p + i, n - i, &c);
		if (len > 1 && utf8 && !fmt_invisible(c)) {
			buf_add(b, s + i, len);
			continue;
		}
		if (len > 1 && utf8) {
			snprintf(e, sizeof e, "\\u%04x", c);
			buf_adds(b, e);
			continue;
		}
		len = 1;
		if ((flags & FMT_ESC_QUOTE) != 0 && (p[i] == '"' ||
		    p[i] == '\\'))
			;
		else if (p[i] == '\n') {
			buf_adds(b, "\\n");
			continue;
		} else if (p[i] == '\t') {
			buf_adds(b, "\\t");
			continue;
		} else if (p[i] == '\\') {
			buf_adds(b, "\\\\");
			continue;
		} else if (p[i] >= 0x20 && p[i] < 0x7f) {
			buf_add(b, s + i, 1);
			continue;
		}
		e[0] = '\\';
		e[1] = 'x';
		e[2] = hex[p[i] >> 4];
		e[3] = hex[p[i] & 0xf];
		buf_add(b, e, 4);
	}
	return (i);
}

char *
fmt_escape(const char *s, size_t n)
{
	struct buf b = { NULL, 0, 0 };

	fmt_esc(&b, s, n, 0, 0);
	if (b.p == NULL)
		buf_adds(&b, "");
	return (b.p);
}

char *
fmt_esc_str(const char *s)
{
	return (fmt_escape(s, strlen(s)));
}

/* Refuse invalid UTF-8 and control characters, naming the first one. */
int
fmt_check_text(const char *s, size_t n, char **cause)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t i, len;
	unsigned int c;

	for (i = 0; i < n; i += len) {
		len = fmt_utf8_len(p + i, n - i, &c);
		if (len == 0) {
			xasprintf(cause, "invalid UTF-8 (byte \\x%02x at "
			    "column %zu)", p[i], i + 1);
			return (-1);
		}
		if (len == 1 && p[i] == '\0') {
			xasprintf(cause, "NUL byte at column %zu", i + 1);
			return (-1);
		}
		if (len == 1 && p[i] != '\t' && (p[i] < 0x20 || p[i] == 0x7f)) {
			xasprintf(cause, "control character \\x%02x at "
			    "column %zu", p[i], i + 1);
			return (-1);
		}
		if (fmt_invisible(c)) {
			xasprintf(cause, "invisible or bidi character U+%04X at "
			    "column %zu", c, i + 1);
			return (-1);
		}
	}
	return (0);
}

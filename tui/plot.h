/*
 * plot.h -- text plots: series of (x, y) points rendered into a grid of
 * character cells, with axes, 1-2-5 ticks, units, reference levels and a
 * legend.  The REPL prints the grid; the TUI draws it, colouring each cell
 * by the series that owns it.  In ASCII mode every byte is ASCII; otherwise
 * braille cells (2x4 dots) give the curves their resolution.
 */

#ifndef STEERLAB_PLOT_H
#define STEERLAB_PLOT_H

#include <stddef.h>

#define PLOT_MAX_SERIES	8
#define PLOT_MAX_HLINES	4

struct plot_series {
	const double	*x, *y;		/* n points, x increasing */
	size_t		 n;
	const char	*label;		/* legend text */
};

struct plot_spec {
	int			 width, height;	/* whole plot in cells, legend included */
	int			 ascii;		/* only ASCII bytes */
	const char		*title;
	const char		*xlabel;	/* with unit: "t [s]" */
	const char		*ylabel;	/* with unit: "r [deg/s]" */
	int			 nseries;
	struct plot_series	 series[PLOT_MAX_SERIES];
	int			 nhlines;	/* dashed reference levels */
	double			 hline[PLOT_MAX_HLINES];
	const char		*note;		/* one line under the plot, or NULL */
};

/*
 * The rendered plot: height lines of NUL-terminated UTF-8 text, and for
 * each cell the series that owns it (0: frame, text or empty; 1 + i:
 * series i), for colour.
 */
struct plot_grid {
	int		  width, height;
	char		**line;
	unsigned char	 *owner;	/* width * height, row-major */
};

/* Render spec into grid; on failure *cause is an allocated message. */
int	plot_render(const struct plot_spec *, struct plot_grid *, char **cause);
/* Free what plot_render allocated. */
void	plot_free(struct plot_grid *);

#endif /* STEERLAB_PLOT_H */

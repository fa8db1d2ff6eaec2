/*
 * lessonname.h -- how a person names a lesson: exactly, by its number, a
 * unique prefix, the name without its number, or a unique part of it.
 * The lesson player resolves the lessons it finds with it, and the class
 * view the lessons its hand-ins hold, which need no lesson files.
 */

#ifndef STEERLAB_LESSONNAME_H
#define STEERLAB_LESSONNAME_H

/*
 * Which of the n names want picks, as a lesson name is given anywhere:
 * exactly, by its number ("5", "05"), a unique prefix, the name without
 * its number or a unique part of it.  Returns the index; -1 when none
 * matches; -2 when several do, with *cause an allocated message naming
 * them.
 */
int lesson_name_pick(const char *const *names, int n, const char *want,
	    char **cause);

#endif /* STEERLAB_LESSONNAME_H */

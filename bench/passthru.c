/* passthru: read every frame and write it again: what a stage pays just to
 * move the stream through a pipe. */
#include "tool.h"

int
main(int argc, char **argv)
{
	gh_reader rd;
	gh_frame f;
	int rc;

	(void)argc;
	setprogname(argv[0]);
	gh_reader_open(&rd, stdin, "<stdin>");
	while ((rc = gh_frame_read(&rd, &f)) > 0) {
		if (gh_frame_write(stdout, &f))
			eprintf("%s", gh_error());
		gh_frame_free(&f);
	}
	if (rc < 0)
		eprintf("%s", gh_error());
	close_stdout();
	return 0;
}

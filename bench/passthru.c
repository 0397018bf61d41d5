/* passthru: read every frame and write it again: what a stage pays just to
 * move the stream through a pipe. */
#include "gh.h"

int
main(int argc, char **argv)
{
	gh_reader rd;
	gh_frame f;

	(void)argc;
	setprogname(argv[0]);
	gh_reader_open(&rd, stdin, "<stdin>");
	while (gh_frame_read(&rd, &f)) {
		gh_frame_write(stdout, &f);
		gh_frame_free(&f);
	}
	close_stdout();
	return 0;
}

/* Scene options shared by the tools that take a scene: -s FILE and
 * --set key=value (applied in command-line order, after the defaults). */
static int
scene_option(gh_scene *s, int argc, char **argv, int *i)
{
	char err[256], *eq, *kv;

	if (!strcmp(argv[*i], "-s")) {
		if (*i + 1 >= argc)
			usage_error("-s needs a scene file");
		scene_load(s, argv[++*i]);
		return 1;
	}
	if (strcmp(argv[*i], "--set"))
		return 0;
	if (*i + 1 >= argc || !(eq = strchr(argv[*i + 1], '=')))
		usage_error("--set: expected key=value");
	kv = argv[++*i];
	*eq = 0;
	if (!scene_set(s, kv, eq + 1, err, sizeof err))
		usage_error("--set: %s", err);
	*eq = '=';
	return 1;
}

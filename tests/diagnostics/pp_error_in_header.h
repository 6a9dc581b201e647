/* A header with a mistake in it. */
static int broken(void) {
    return 1 +;
}

/* Included twice on purpose: no guard, each inclusion prints again. */
printf("%s %d after line %d\n", HEADER_LABEL, __LINE__, include_line);

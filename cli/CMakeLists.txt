# The command-line tool; lands with the CLI work.

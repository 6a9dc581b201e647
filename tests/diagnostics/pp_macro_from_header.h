#define SCALE(v) ((v) * undefined_factor)

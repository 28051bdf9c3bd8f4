# corpus case: the evaluation budget must be positive numbers (seconds, MiB)
options:
  time_limit: -1
  memory_limit: lots
facts:
  - n(0)

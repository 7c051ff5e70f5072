link:
  transport: ethernet

service:
  threads:
    control: {period_s: 0.02, budget_s: 0.002

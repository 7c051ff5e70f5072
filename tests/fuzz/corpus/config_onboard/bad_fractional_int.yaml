planning:
  termination:
    c_thre: 2.5

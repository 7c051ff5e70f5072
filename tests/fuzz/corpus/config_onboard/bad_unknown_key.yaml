# A misspelt key.
mapping:
  voxle_size_m: 0.1

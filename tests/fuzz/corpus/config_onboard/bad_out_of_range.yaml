# Half a metre per voxel is fine; five is not.
mapping:
  voxel_size_m: 5.0

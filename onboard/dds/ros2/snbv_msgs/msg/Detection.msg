# One instance mask of an RGB frame: its COCO class id and the detector's score in [0, 1].
uint16 class_id
float32 score

#pragma once
// `snbv_sil render`: PNG pictures of scenes (overview + camera frames) for a person to check.
int renderCommand(int argc, char** argv);

#pragma once
// `snbv_sil world`: the SIL world as its own process (see world.cpp).

int worldCommand(int argc, char** argv);

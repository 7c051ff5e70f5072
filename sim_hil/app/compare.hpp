#pragma once
// `snbv_sil compare`: the planners × missions × seeds in parallel (child processes of
// `snbv_sil mission`), aggregated into DIR/report.md (the paper's Table 2 and Figure 3
// shapes, the paper's own numbers beside ours, its claims checked on our data).
int compareCommand(int argc, char** argv);

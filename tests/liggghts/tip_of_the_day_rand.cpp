// Preloaded (LD_PRELOAD) into the LIGGGHTS case error_law_tip_of_the_day only: rand() returns 1,
// so LIGGGHTS-PUBLIC's Error::all takes its one-in-ten "Tip of the day" branch on every run
// (rand() % 10 + 1 == 2) instead of at random (liggghts.asan.supp says why that matters).
extern "C" int rand() { return 1; }

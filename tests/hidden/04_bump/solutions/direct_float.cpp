// A correct lab 04 written differently from the reference: every formula evaluated directly in
// float (tests/04_bump/mistakes/correct_steps.inl with nothing planted). It must earn every
// point, visible and hidden, so the tolerances accept correct float code.
#include "tests/04_bump/mistakes/correct_steps.inl"

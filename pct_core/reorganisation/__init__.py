"""Online reorganisation runs (`pct reorganise`): episodes played while the hierarchy reorganises
its own parameters from its units' errors, the learnt values carried across episodes."""

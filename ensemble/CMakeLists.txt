doorsim_module(ensemble)

doorsim_module(scenarios)

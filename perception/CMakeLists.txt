doorsim_module(perception)

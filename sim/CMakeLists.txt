# Empty for now

handle:
  kinds: {[lever]: 1}

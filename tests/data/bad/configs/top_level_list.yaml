# expect: expected a map
- method: ilpo
- seeds: 1

study: x
---
seed: 3

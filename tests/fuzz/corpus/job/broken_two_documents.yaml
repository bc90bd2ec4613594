cables: []
---
cables: []

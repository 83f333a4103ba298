fc: {core_id: 1}
---
fc: {core_id: 2}

%YAML:1.0
---
format: "doorsim.ensemble"
format_version: 2
manifest_hash: cafe
seed: 1.
min_precision: 9.4999999999999996e-01
margins: !!binary |
   MjYgICAgICAgICAgICAgICAgICAgICAgAAAAAFKE7z/j1O4/
reductions:
   -
      reduction:
         retained_variance: 8.4999999999999998e-01
         use_pca: 1
         mean: !!opencv-matrix
            rows: 1
            cols: 1296
            dt: f
            data: !!binary |
               MWYgICAgICAgICAgICAgICAgICAgICAgBXyVwLbDh6YAAAAAAAAAAAAAAAAAAAAA
               AAAAAAAAAAAFfJXAAAAAAAAAAAAAAAAAAzxmgyk+olAMwZdkUz4/s3e7Ux4dPmbWWjzRQwrBhFqUPr9qwD0GLCU+
               +5oKwTHWTzwpwEM+TywNwT5JDj1rNA7BSR9VwDdW4rqkkTI9kPSGO+J/PT1N+i09
               sHaMO206qz0tk5XA07FYO0ZdkjuDp7471ZtQOw3rujubIgg8FErwwP6RHbv5Gg1A
               ne/9PmLLzLslC5g+udkPwSq7iT6a0Zo8dAixPTgVsrsMtu/AjukBP1N3pj3LJYc+
               QBXYwNMQATzqXaE+q9wOwSXNgjzjQuzAnaRTwPbFzzpaLNO8VWFlu+m/5rzvgM68
               jmVvu21iU71MlJXAzIVcO4b8kjvh/b87/stZO5LnvDvAiQw87SPwwDaNPbvSYg1A
               0RIAP3Fo27twVZg+ltQPwW6DiT6gaZQ8cZ6wPVs8p7sZnO/AfLgCPwhmpT23bYc+
               D+DXwB3HDjzPqKE+FdoOwU4XhDzUCuzAwRhXwGXDaTqTUoE9H0tePRZY0T0vBIs9
               3sdjPfOfJj67OJbA6IbfOpDLh7oWbqG7zqIXOay5Pbz3Jlk7X6dwwEbOLb8vUG5A
               nH6vP5YVe77bo1k/Vw2dwKDPB0AjIo++/OVnP6OpMb5aSlPA9JeGP2niQD/gQAY/
               WFtJwAauPjmI41o/g++awAKkBT1+3Z3A2GhWwHvYWrtyOBS9ypuZvU5F1b3hqkK9
               4fKbvS7f/b2+DpbAogTrOgQLrrpHZJK7BUk/OZiVJ7xY7Y47XGmAwAUiKr/6rmxA
               OOm/P2Dic77tulY/r2KhwGNAC0B9gJa+JvRmP/B9OL7dfVzAWhKIP4IJRD97jAc/
               nD1dwCLgFDudJ2k/7VuewDzpDj1FcqTAsiNVwBZTKjuLMzY9hVXOO1a2SD1kFDM9
               YLvXO5RKrz2ZoJXAg1aquz0I/LtgSSe8lLC6u8k7H7zoFWC83HnrwM8BFjp7txBA
               VCwAP0GyzbtXfqo+pWgNwfGT6j5L5yg9zoQgPuoZbbx5jerADHYHP+r8Fz5ULI4+
               WeDTwNdcqDwtgqs+XrwLwXSVujzUDenAVrBTwLDVQ7t16uC8WavUu254Ar0xVN68
               TaTcu7EbYL3IoJXAIb2qu9At/LsPaye8GnS7u+F3H7yDHGK8c27rwDHrEjqU1xBA
               Kt4AP6EPzrvWv6o+o2gNwcGT6j4K3yg9lIUgPlizbLwZgurAyCcIP+j8Fz7BeI4+
               6MDTwJpHqDzNPas+XLwLwXpLujzx5OjAfQJWwL+ltLzoXns9xMEzPQa9vj1O1X09AAAAAAAAAAAAAAAjl0TwQAAAAAAAAAA
               AAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAAAAAAAAAAAACOXRPBAAAAAAAAAAAAAAAA
               jl0TwQAAAAAAAAAAjl0TwQAAAACOXRPBkmiWwNmuurl0ej08rFE9OmIqPTyxRlg8
               pnYjOgmlKT1op5XAP5OEO+GDqTsM4uM7Gp+QO6aa8Tv1y1g8irnrwHGg57uLFBdA
               nMT4Pifaz7usvJY+KmYPwco7kz7Wyag8P1q2Pbx717v4b+vATjsAP62+qz2ul4Q+
               0rDPwEdPGDwzFZ8+bTsOwWr/hTwf1OPA2YWVwC0RnjmbyOK6iSMyur4sBbvbjei6
               cFBMumhbq7rIfZXAIgUtOvkGKjrsu3M6EOY3OgaWRjpwxpA603ESwVrqtjy4R7M9
               NIR2PdDWHrsq1Yk8zvoSwYpuJD2tq5C6ZIFMPNU/+TouLhLBj+BlPVT28jtNcoo8
               B24SwQkzhTyslLQ8g+MSwTP51jv5+hLBPl+WwN2EpzvRbB+7O8DjPJMGMj29tus7
               rr8QPTy08DxB0ZXAL6X1ukxrrroePIq77nceu/vWKrzSZjy7AVDmwCeL5L4dWGs/
               fvU3P+5Enb1c4Kk+QKrfwCJNjT/Myxi+ZioUPwIQ2L1EcdrAwTK6PsIA1D7Oomg+
               fjzpwOnJMr0fgdI+f9HcwJPYKzs1Lv7AQTiXwE3nQbu+4zs9mDukuyzEbjt7oQ09
               FlcevD/4lj01rpbAa+QMO7Qd+blfcsu7fl7kNpPLTrzVd8c7xl51wApJFL8WwG1A
               yCe1P/A4br6BCkg/f7+XwN0TF0AY8o2+j3hiPxaLOL5wB0TAYXuAP5wxQj/TWAA/
               cDxIwIyy2jtSWFU/TCGQwILxAj2FNZfANMWVwFw7o7kqeEO8okc2vIbZnLx1OWq8
               sOwZvAGay7yRhJXACy7NtwDkqTlSLw46JvaUuO6PKbhqw4M5KzgJwd8ok71NRBY/
               aAS8PraKKjxpyjM+uB4KwXRcZD5FWf+7xc4sPrxouTwpeQjB/5SjPs9YyD3gdTc+
               i5cIwfQeTTz7AFI+Qf0KwQ1PJz1KygvBBXyVwLbDhykAAAAAAAAAAAAAAAAAAAAA
               AAAAAAAAAAAFfJXAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAA
               AAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAAAAAAAAAAAACOXRPBAAAAAAAAAAAAAAAA
               jl0TwQAAAAAAAAAAjl0TwQAAAACOXRPBg2uWwMHseroWBjY8rhaTOfOVPTwwtEw8
               uHMrOSd6IT2YxZXA4q/MuzGLELzKP0q8RqwAvB9mTrwBEbO8hxDmwNx4zru43BpA
               Th/7PktA1rvgbao+YagMwSyO+j6ZfzI98OcmPv2skLxNruXAaMQFP4gJHj4Vkow+
               053KwLBCtDyyzqk+WbMKwT/xuDzSyN/AI4SVwFSZULYXv5y6a/nDuOTRoboXv5y6
               a/nDuE7zM7oKfJXAa/nDuGv5w7gikwq5a/nDuGv5w7gbZ9e5zMwSwVw3YTobLU49
               9LdMPVw3YTryioM8EVsTwX9AnzpcN2E6XDdhOjKLdztPyhLBGy1OPX9AnzoYXJA8
               zMwSwVw3YTryioM8EVsTwTKLdzuRJBPBs+iVwJKMPLxIkIA568HJPGToED1oOsM7
               z8/lPNNUljzoPVPAFUt4PKywyDxV4xY9BK96PIjhrjzfgaQ8JQTuwA2z3r74XWU/
               HOI1PwNMnb0FZ6g+UrXnwD9PjD+DoBe+d6kUP0qu073EFuLArj+6PiyK1T7HB2U+
               3FjxwLQNML3h1M0+PwflwJN6uzr//QLBWMmWwCbE/zpyuh09EOrduxYi+DsfiPs8
               cUsKvFAhgz0sYlXAyCMQPZ8Jgj1fjZw9DygcPZwvez2ribs9qeCGwJnXEL8NK21A
               lgOyP6O8aL4jjUg/NLKkwFS5FkBPcIu+mMBmP2UwLL7Lb13AJIWBP13rRj9sFQA/
               C4NhwPPoMDzlZlQ/5aidwD5NFj3YWaPAaaaVwF41Hju+ly28CbUJvPc1grzrN0G8
               7lzpu3Q7iLwlz1LAwEn3O9lpmjsRQSg8QV7yO3SWeztzQgY8elUKwVmbgr31fw0/
               FuiuPomcGTx3Hi4+1IYLwbKeWj5veKm7QdcjPnrZiDwAnQnBxuOZPuBWxD3EMyw+
               0N4Jwe0zUzy1DUo+ZWMMwQIiGD2fXQ3BY+mVwKVIYDz5dJU5ufPJPHNAET37a8U7
               VIznPIIglzxmclPAjrGLvIh647xwcy29i32OvFUy/byfDLK8RQTuwB+63r76WGU/
               FOA1P6qKnb23Yqg+wrXnwPFKjD8PrRe+TJ4UP3un0736F+LAbDS6Pp9j1T5e9mQ+
               IlnxwIWyML0Zz80+gQnlwI6fnzoq/gLBYsqWwBE4VbvdBRw9g1/uu5qfADxF3fo8
               8UoGvB5KgT1roFXAuI8KvRFghr1FR6a95pwXvTLjlb3LobC9N4OGwGV2Eb96emxA
               m52xP6dGY74ErUg/92SkwKEhF0D09Yq+pwRnP3qPLL4Rv1zAV5GBP5roRT8Ht/8+
               LTRhwC5qFDxTC1Q/uxidwAv7ET3xI6PAb6WVwCQwJrsYrC28shAIvL/Ngbwjt0C8
               xLfku5vPh7xG0lLALufwu0Rtmrs9KCS8VTXvuyVHhLvJfwW81VgKwVJ/gr23kg0/
               hOyuPhzWJzyaxi0+fo8LwWvUWD7Mr567h5oiPj5yizyBognB+ACaPj33wj3OhSw+
               JeAJwWvoSDyUzEk+3m0MwXoOGD3RXQ3BO8OVwGzrwjlan5U62o64PB9P/zz4Rak7
               5nXHPEBnXjz49R7AwQwJun38rbqvHvi6w/8NurkwLLuIHbO5fGfywMA92r4TFGE/
               jxc0P2upnb3XDac+u1HswMQ+iz8YEhe+FqAUP97hz72Uf+bA8yS6Pq0K1j4uBWI+
               Ev31wEsBLr0fzMk+GsvpwCIssjkSJgXBjqaWwNcfubhuZQ09/KLzuyAaGDzqiOk8
               Jdr2u22EcT1WBh/AgwfUOYR54rnWBWG6Jb8rOm/CMLt799g65WWNwCtnD7/XgmtA
               qUivPzFGYb4Dp0g//byrwAO5FkAoAYq+Ij9pP/uMJL5WT2vAMu+BP3gNSD/ZSf4+
               BbpvwKJWMjyy7FI/vaGkwEMWID25xanALZyVwIYEV7iv5R68t2PmuwKvZrwfkym8
               ZcjBu+pkVbwu8h7AQeogOG0v57hCV5W3rqHzN2Ny/LjfZ9G3KfcKwWkLcL3dCgg/
               NW6nPnvDFzxmgyk+olAMwZdkUz4/s3e7Ux4dPmbWWjzRQwrBhFqUPr9qwD0GLCU+
               +5oKwTHWTzwpwEM+TywNwT5JDj1rNA7BSR9VwDdW4rqkkTI9kPSGO+J/PT1N+i09
               sHaMO206qz0tk5XA07FYO0ZdkjuDp7471ZtQOw3rujubIgg8FErwwP6RHbv5Gg1A
               ne/9PmLLzLslC5g+udkPwSq7iT6a0Zo8dAixPTgVsrsMtu/AjukBP1N3pj3LJYc+
               QBXYwNMQATzqXaE+q9wOwSXNgjzjQuzAnaRTwPbFzzpaLNO8VWFlu+m/5rzvgM68
               jmVvu21iU71MlJXAzIVcO4b8kjvh/b87/stZO5LnvDvAiQw87SPwwDaNPbvSYg1A
               0RIAP3Fo27twVZg+ltQPwW6DiT6gaZQ8cZ6wPVs8p7sZnO/AfLgCPwhmpT23bYc+
               D+DXwB3HDjzPqKE+FdoOwU4XhDzUCuzAwRhXwGXDaTqTUoE9H0tePRZY0T0vBIs9
               3sdjPfOfJj67OJbA6IbfOpDLh7oWbqG7zqIXOay5Pbz3Jlk7X6dwwEbOLb8vUG5A
               nH6vP5YVe77bo1k/Vw2dwKDPB0AjIo++/OVnP6OpMb5aSlPA9JeGP2niQD/gQAY/
               WFtJwAauPjmI41o/g++awAKkBT1+3Z3A2GhWwHvYWrtyOBS9ypuZvU5F1b3hqkK9
               4fKbvS7f/b2+DpbAogTrOgQLrrpHZJK7BUk/OZiVJ7xY7Y47XGmAwAUiKr/6rmxA
               OOm/P2Dic77tulY/r2KhwGNAC0B9gJa+JvRmP/B9OL7dfVzAWhKIP4IJRD97jAc/
               nD1dwCLgFDudJ2k/7VuewDzpDj1FcqTAsiNVwBZTKjuLMzY9hVXOO1a2SD1kFDM9
               YLvXO5RKrz2ZoJXAg1aquz0I/LtgSSe8lLC6u8k7H7zoFWC83HnrwM8BFjp7txBA
               VCwAP0GyzbtXfqo+pWgNwfGT6j5L5yg9zoQgPuoZbbx5jerADHYHP+r8Fz5ULI4+
               WeDTwNdcqDwtgqs+XrwLwXSVujzUDenAVrBTwLDVQ7t16uC8WavUu254Ar0xVN68
               TaTcu7EbYL3IoJXAIb2qu9At/LsPaye8GnS7u+F3H7yDHGK8c27rwDHrEjqU1xBA
               Kt4AP6EPzrvWv6o+o2gNwcGT6j4K3yg9lIUgPlizbLwZgurAyCcIP+j8Fz7BeI4+
               6MDTwJpHqDzNPas+XLwLwXpLujzx5OjAfQJWwL+ltLzoXns9xMEzPQa9vj1O1X09
               gHstPY/gBz5KOFTA1jYLPUHNVz28VI89vmYJPWILST2Ln4Y9RTmGwEQyKr9OIW1A
               meiuP+AXd75nX1k/VbuqwIl+CEAtY42+ELpqP95FLL5dTG7AbxeHP4HBQz8LdQY/
               ih1mwLFSLDu2UFk/wImowEj6Dz31b6vA7eRUwKTqzDwK1Ra9DLZ6vbUrur00FC29
               t31vverJxL2H+VPAmq0BPdKNTj30MIc94+gBPS40Pz0dg3c9A6WNwP7TJb/6JmtA
               JvC7P/mrcL7nHFY/cf+uwOxpC0ChWJW+x0ZpP7VjMb4UcnfA6YaIP59FRj+qAwc/
               XKx4wIGKgztCJGY/0wCswMKwFj2HlrHAqAVWwHYYuTyowXo9Inw0PTtEvz32Y349
               T8IvPfUuCD4MdFTADcEHvemmYb3i6Ze9XRIHvRXCdL11Q4G9rOCFwKfqKr+ucWxA
               X4yuPxAScr46glk/YW+qwC/rCECrQo2+EQ9rP6OzLL7GpW3AYDCHP03WQj8rMgY/
               w+BlwNWTqzr3Alk/hP+nwBQGCz3LQ6vAyexUwIlr2rxQYBe9Z8x8vczSur2LEi69
               nf5xvRpXxr1dF1TAAGH5vMlxWL0YXY69US78vBaHY71/RWq9CEuNwMZQJr/ofGpA
               IYa7PyCua77KPFY/L6+uwE7VC0B94ZS+ralpP5LgMb5rvXbA8o2IP/F1RT+C0gY/
               E1t4wLggJzuzu2U/E2+rwFwQEz2yY7HASa5VwEu+vLcvnnQ9WAAfPaF/tD3VF3E9
               puAUPa3K9T3k/x7A2XppOe0qGrpisni6kr+tObDqI7sVPmk6+7qNwGg6KL9mHWtA
               FuOtP8lRcL5xEFk/DyOywE4qCUBfdYy+sLVsP67QKL6A8HzAz1aHP0RLRD/49AU/
               TnN2wGwpIjujglc//I2vwIQLEj1RxrLA4XBUwFUl9LhKnxW9ipdevYq/q70L+CG9
               M6ZNvSKGrb2o/Rmanifest_hash7A2YrIOfYTBLq1fyu6JO72OQAsALuRk4Q6MLeUwIH8Ir8K52hA
               OMW4P4o3ar5FhVU/bE22wCq3C0A+SJS+/RZrP9t/LL5E84LAZq6IP/WjRj8kBAY/
               ZAeEwIOxWzvZ/GI/OAOzwJZTGD29ibjA4f0ewMIxb7iYCdw7tcNjOV9U3zuZa8E7
               P8xhOabn8zu7jZXAX6xAO52JhTsgZKs7Ry4xO3AMoDtsVtI7jdrywCluPjm3UgdA
               5+oAP3Ci2rvUVpg+EhQQwShhgz5YO408oGytPV6WkrvdJPLAigwDP/Qpoj2eR4g+
               jMrcwCIUBjxWQaI+dTYPwe/dgDxK3PDAfSkfwCeMzLpIBYU6W95IvN2KJ7wDH9A5
               P8hKvM4U5jrr9JXAutitOtIQt7qtG4a7GzbbN8w4JrwC8B87GbuAwOMILL+OlGlA
               O4muPyu7eb5X9lo/8VGkwDeJBUDfRYm+PGBpP+JlKr5UMmXA47GHP1oaQj89RQg/
               NmpdwHYnELkz2Vo/2C6jwKabGT342afA5P0ewPVbi7gTkNE7y+kLuah+0Dssdbk7
               YUq2uBwl6jtolZXAEneVuwNn5bt9XxS8uz2YuzsGB7wpbCi8UZ7uwM+Ppju6qQpA
               QbcBP8ISy7uD4Kk+JtINwYYp4D6QSCM9LLEcPgrVTLzGXu3AT3kIP1BWFD7Kw44+
               lybZwOy8ozzxbKs+CFUMwR6FuTyeKu7AvxMfwMEFQztMmSQ7fgMivETc3Lu50P46
               xngavMGCgTsssVPABlT+PBtxPD11ZIE9mXTwPJj1KT2aLlA9hZiOwKUQKL+e9WdA
               YBWuPxlMdr7wJVo/pAKywB2nBUCwPYi+cE9rPzf3Jr5yJIDAx/qHP+jIQz8xHQg/
               x0Z6wB1vkzpx5Fg/gNawwJMEGj1VcLXA2RMfwM0CeLt3mh87P2sjvLy63rt4Bfk6
               qeYbvO8KfDsp11PA25P4vB+iRr3Z14i97iTtvPOLTr3qc0i9W0OOwPWpKL++SmdA
               dbStPyDHcb4MSVo/ILSxwHwUBkDyI4i+FL9rP91rJ77zn3/AmwyIP/8EQz9Z3gc/
               lQd6wAca2jfzi1g/VkuwwHvBFT0WRLXAFg0fwBQRDrmoO1I7Rt8NvK+woLsMGy87
               dQQDvETcnDtq/B7AC3FROcMCIbpZ3V26My18OV2IB7tZDSY6FxKWwHl7Jb+YqWVA
               tyqtP2IPcL4ocFk%YAML:1.0
---
format: "doorsim.ensemble"
format_version: 2
manifest_hash: cafe
seed: 1.
min_precision: 9.4999999999999996e-01
margins: !!binary |
   MWYgICAgICAgICAgICAgICAgICAgICAgAAAAAFKE7z/j1O4/
reductions:
   -
      reduction:
         retained_variance: 8.4999999999999998e-01
         use_pca: 1
         mean: !!opencv-matrix
            rows: 1
            cols: 1296
            dt: f
            data: !!binary |
               MWYgICAgICAgICAgICAgICAgICAgICAgBXyVwLbDh6YAAAAAAAAAAAAAAAAAAAAA
               AAAAAAAAAAAFfJXAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAA
               AAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAAAAAAAAAAAACOXRPBAAAAAAAAAAAAAAAA
               jl0TwQAAAAAAAAAAjl0TwQAAAACOXRPBkmiWwNmuurl0ej08rFE9OmIqPTyxRlg8
               pnYjOgmlKT1op5XAP5OEO+GDqTsM4uM7Gp+QO6aa8Tv1y1g8irnrwHGg57uLFBdA
               nMT4Pifaz7usvJY+KmYPwco7kz7Wyag8P1q2Pbx717v4b+vATjsAP62+qz2ul4Q+
               0rDPwEdPGDwzFZ8+bTsOwWr/hTwf1OPA2YWVwC0RnjmbyOK6iSMyur4sBbvbjei6
               cFBMumhbq7rIfZXAIgUtOvkGKjrsu3M6EOY3OgaWRjpwxpA603ESwVrqtjy4R7M9
               NIR2PdDWHrsq1Yk8zvoSwYpuJD2tq5C6ZIFMPNU/+TouLhLBj+BlPVT28jtNcoo8
               B24SwQkzhTyslLQ8g+MSwTP51jv5+hLBPl+WwN2EpzvRbB+7O8DjPJMGMj29tus7
               rr8QPTy08DxB0ZXAL6X1ukxrrroePIq77nceu/vWKrzSZjy7AVDmwCeL5L4dWGs/
               fvU3P+5Enb1c4Kk+QKrfwCJNjT/Myxi+ZioUPwIQ2L1EcdrAwTK6PsIA1D7Oomg+
               fjzpwOnJMr0fgdI+f9HcwJPYKzs1Lv7AQTiXwE3nQbu+4zs9mDukuyzEbjt7oQ09
               FlcevD/4lj01rpbAa+QMO7Qd+blfcsu7fl7kNpPLTrzVd8c7xl51wApJFL8WwG1A
               yCe1P/A4br6BCkg/f7+XwN0TF0AY8o2+j3hiPxaLOL5wB0TAYXuAP5wxQj/TWAA/
               cDxIwIyy2jtSWFU/TCGQwILxAj2FNZfANMWVwFw7o7kqeEO8okc2vIbZnLx1OWq8
               sOwZvAGay7yRhJXACy7NtwDkqTlSLw46JvaUuO6PKbhqw4M5KzgJwd8ok71NRBY/
               aAS8PraKKjxpyjM+uB4KwXRcZD5FWf+7xc4sPrxouTwpeQjB/5SjPs9YyD3gdTc+
               i5cIwfQeTTz7AFI+Qf0KwQ1PJz1KygvBBXyVwLbDhykAAAAAAAAAAAAAAAAAAAAA
               AAAAAAAAAAAFfJXAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAA
               AAAAAAAAAAAAAAAAjl0TwQAAAAAAAAAAAAAAAAAAAACOXRPBAAAAAAAAAAAAAAAA
               jl0TwQAAAAAAAAAAjl0TwQAAAACOXRPBg2uWwMHseroWBjY8rhaTOfOVPTwwtEw8
               uHMrOSd6IT2YxZXA4q/MuzGLELzKP0q8RqwAvB9mTrwBEbO8hxDmwNsHiEUGFux1AugREPzo5hEEV7b8+0jbSQjTLr0Nm66dCfPwbQ27Uk0L7CaVC
               mAAIQy4Tx0JGWvZD4ZkgQ5BtI0M0A+RCxBkXQ+DsC0P97r9CohYkQLLpl0D9xNo/
               5A4HQHjwLkJo/wFBbLGMQEH9KEB/EsBCC+AHQZf3XkLKAgJA4vAIQKO8ZEF8vgFB
               GhciQBqd0EA4Z9lAM69jQEFCgUFHUppAb5DbQWL+3EGr0CBCHybZQXMBj0FpexpC
               sD2rQTPCkUEqTDdC4xaXQiT+HkI/pN9Bi41bQlOKxEG6KLVB7qrEPse5yD+6xkE/
               n45qP1qGpkCQ0Q5AHUuwPmL4LD/aFFRAz7qRP9m1hkB9VaU+F+TrP1kv3D/J+FBA
               C+jOPiydFEFcsOw/LqmnPsE7zkDGexw/kp+GQU442kEOo4lBr+SlQUcCw0EGw25B
               JuzJQZJo7UB6lqZBJ0KxQR+u1kEbNrpBfEPzQdgjekFQ8wtBRSAXPyPA1T+J0uA+
               Aw10P+hBe0AKMoZAnwmgPna8BD+Yyk5AnFKpPwpdg0BZxGs/73v5PyA00j+czHVA
               NsUGPwfFBEF4UFNAiGmYPksCFUGUCiA/n+crQm2cn0Ij/BdChcYWQmUQwUHmUAFC
               N0sqQnmPi0G3SVZDaU+0Qq7BC0M1BppCKJOaQn9S40Lk6iBCLOIpP8tTdEAjqTw/
               AKWFP9CTDUG3WylAkkApPx2E1D+EbyxBO1wBQHUWtkAKlBw/yECaP6Z6hkBUKiFA
               C+UeP8p5PUGJpRFAjT85P7VN6kAjTHE/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
               AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
               AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/
               AACAPwAAgD8AAIA/AACAPwAAgD8AAIA/WR91QRrviEJgsxJCMGTjQi61CkIKFqhB
               DSycQsOmJEGbzQRCOzJNQv8mHELAmd9BH8spQr+k2UEAR2dB5UDZPmAeeEH1v6M+
               gFK3P/e220C5UyhAyMxJP7uJLz+sPNJA/8n7P52kTEEpM9s+19S3P0RrAkAJ5D5A
               46ySPiiV6EDAXB9ANp0aP7rcZ0HPEcI+u3nWQnE1BUfBy79CQsqNREwwv0LBy79C
               QsqNRJFhV0NlUTxHQsqNRELKjUR+hUhEQsqNRELKjURNAIFDglJDQJ/C9kKVGgpA
               HB0KQJ/C9kJWbARBJHwuQ2B8rkKfwvZCn8L2QuGA4EFkRUNAlRoKQGB8rkJJVv5A
               glJDQJ/C9kJWbARBJHwuQ+GA4EEhTw5Bg/NtQpxKcEJ+NUBCZyb4Qf5arkEvCD5C
              u22EcT1WBh/AgwfUOYR54rnWBWG6Jb8rOm/CMLt799g65WWNwCtnD7/XgmtA
               qUivPzFGYb4Dp0g//byrwAO5FkAoAYq+Ij9pP/uMJL5WT2vAMu+BP3gNSD/ZSf4+
               BbpvwKJWMjyy7FI/vaGkwEMWID25xanALZyVwIYEV7iv5R68t2PmuwKvZrwfkym8
               ZcjBu+pkVbwu8h7AQeogOG0v57hCV5W3rqHzN2Ny/LjfZ9G3KfcKwWkLcL3dCgg/
               NW6nPnvDFzxmgyk+olAMwZdkUz4/s3e7Ux4dPmbWWjzRQwrBhFqUPr9qwD0GLCU+
               +5oKwTHWTzwpwEM+TywNwT5JDj1rNA7BSR9VwDdW4rqkkTI9kPSGO+J/PT1N+i09
               sHaMO206qz0tk5XA07FYO0ZdkjuD PGLXQXp23UFEyIdCT8gyQpYO4UHWp5hBaio1QgbI+EEsRwJCjUffPtaIyz/PjEo/
               2OptPxwmq0Dr2BBA5K7FPiBHLT8oglZAUo6RP3gKjUCznLc+D0nsP2jU2T/yr1ZA
               v93tPjwZIEFPgvI/+Te7PtOO30A5AUA/51aCQZp7471ZtQOw3rujubIgg8FErwwP6RHbv5Gg1A
               ne/9PmLLzLslC5g+udkPwSq7iT6a0Zo8dAixPTgVsrsMtu/AjukBP1N3pj3LJYc+
         AqDEJYk6tBlqfOQTr+4UGzmIZB
               cMf9QSwJD0H3qb9BnAbIQbK0m0HMY4FBXlfAQTW7lkFy2g9BRaEpP3      aA2T+xZuA+
         QB   X Y
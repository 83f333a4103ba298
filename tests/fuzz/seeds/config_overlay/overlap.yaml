periph: {gpio: {base: 0x1A104000}}

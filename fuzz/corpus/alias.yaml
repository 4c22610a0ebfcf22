name: x
duration_s: 1
coupling: &c {ideal: true}
bench: *c
#set coupling.ideal=yes
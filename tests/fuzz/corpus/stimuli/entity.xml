<!DOCTYPE s [<!ENTITY x "y">]><stimuli/>

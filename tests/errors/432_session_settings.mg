% language.md 11.2: the session settings are accepted with any arguments, the words ON and OFF
% included, with parentheses or without, and ignored with one warning per name
SetAutoZ( OFF )
SetAutoZ ON
SetAutoZee( ON )
setlinewidth( 100 )
SetBeepSoundOnError OFF
SetScratchDirectory C:\Temp\mg
Variable x'
x' = -x

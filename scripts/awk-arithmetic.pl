#!/usr/bin/perl
# Lists FILE:LINE of arithmetic in the awk programs of shell scripts and awk files: a whole .awk file, or a
# shell script's single-quoted strings that read as awk programs (braces with a field, BEGIN, END or
# printf: a program handed to awk directly, through -f <(printf %s '...'), or kept in a variable first).
# Arithmetic: an operator between operands, += or -=, or a numeric function (sqrt exp log sin cos atan2),
# once the program's strings, regular expressions, comments and field indices ($(i + 1)) are blanked;
# counting (n++, n--) is not arithmetic here. The shell is read with its quoting (single, double, $( )
# inside double quotes, comments), so an apostrophe in a comment does not open a string.
use strict; use warnings;

# the single-quoted strings of a shell text: [offset, text] each
sub single_quoted {
  my ($t) = @_;
  my @out; my @stack = ('N'); my $depth = 0; my $i = 0; my $n = length $t;
  while ($i < $n) {
    my $c = substr($t, $i, 1); my $st = $stack[-1];
    if ($st eq 'D') {
      if ($c eq '\\') { $i += 2; next }
      if ($c eq '"') { pop @stack; $i++; next }
      if ($c eq '$' && substr($t, $i + 1, 1) eq '(') { push @stack, 'P'; $i += 2; next }
      $i++; next;
    }
    # N (top level) or P (inside $( ) or ( ))
    if ($c eq '\\') { $i += 2; next }
    if ($c eq '#' && ($i == 0 || substr($t, $i - 1, 1) =~ /[\s;(|&]/)) { my $e = index($t, "\n", $i); $i = $e < 0 ? $n : $e; next }
    if ($c eq "'") {
      my $e = index($t, "'", $i + 1); $e = $n if $e < 0;
      push @out, [$i + 1, substr($t, $i + 1, $e - $i - 1)] unless $i > 0 && substr($t, $i - 1, 1) eq '$';
      $i = $e + 1; next;
    }
    if ($c eq '"') { push @stack, 'D'; $i++; next }
    if ($c eq '$' && substr($t, $i + 1, 1) eq '(') { push @stack, 'P'; $i += 2; next }
    if ($st eq 'P' && $c eq '(') { push @stack, 'P'; $i++; next }
    if ($st eq 'P' && $c eq ')') { pop @stack; $i++; next }
    $i++;
  }
  return @out;
}

for my $file (@ARGV) {
  open my $fh, '<', $file or next;
  local $/; my $text = <$fh>; close $fh;
  my @progs = $file =~ /\.awk$/ ? ([0, $text]) :
    grep { $_->[1] =~ /[{}]/ && $_->[1] =~ /\$(?:\d|col\[|\(|NF\b)|\bBEGIN\b|\bEND\b|\bprintf\b/ } single_quoted($text);
  my %seen;
  for my $p (@progs) {
    my ($off, $prog) = @$p;
    my $q = $prog;
    $q =~ s/"(?:[^"\\]|\\.)*"/""/g;                        # strings
    $q =~ s{(^|[~(,!&|]\s*)/(?:[^/\\\n]|\\.)+/}{$1//}gm;  # regular expressions
    $q =~ s/#[^\n]*//g;                                    # comments
    1 while $q =~ s/\$\(([^()]*)\)/\$_/g;                 # field indices $(i + 1)
    $q =~ s/\+\+|--//g;                                    # counting
    my @ql = split /\n/, $q, -1;
    for my $k (0 .. $#ql) {
      my $l = $ql[$k];
      next unless $l =~ /[\w\])\$]\s*[-+*\/%^]=?\s*[\w(\$.]/ || $l =~ /[-+*\/]=/ || $l =~ /\b(sqrt|exp|log|sin|cos|atan2)\s*\(/;
      my $line = 1 + (substr($text, 0, $off) =~ tr/\n//) + $k;
      print "$file:$line\n" unless $seen{$line}++;
    }
  }
}

#!/usr/bin/env python3
"""Spectral data of the Cornell box, and their conversion to linear sRGB.

Run it with plain python3 (standard library only):

    python3 Data/Cornell/spectra.py

It prints the converted colours and writes colours.json next to this file.

    python3 Data/Cornell/spectra.py --check [SCENE.json ...]

writes nothing: it checks that colours.json is what the spectra give (to its six decimals), and
that every object's diffuse colour in each scene is one of its surfaces' and every light's its
lamp's radiance; the exit status is 1 if not (the test suite runs it on the Cornell scenes).
README.md in this folder gives the provenance of every table and spells out
the conversion; the short version:

  * grid: 1 nm steps from 400 to 700 nm (the range of the Cornell tables);
  * reflectances (4 nm) and the lamp (100 nm) are interpolated linearly onto
    that grid; nothing is assumed outside 400-700 nm (integrands are zero);
  * integrals use the trapezoidal rule on that grid;
  * a surface's colour under the lamp is
        C_s = integral(R E cbar) / integral(E ybar),   cbar = xbar, ybar, zbar
    taken to linear sRGB with the matrix built from the Rec. 709 primaries and
    the D65 white point;
  * white balance: each channel is divided by the same channel of the lamp's
    own colour (integral(E cbar) / integral(E ybar), also in linear sRGB), so a
    perfect white reflector (R = 1) comes out as exactly (1, 1, 1).
"""

import json
import os
import sys

# ---------------------------------------------------------------------------
# Measured data (numbers only, transcribed; see README.md for the sources).
# ---------------------------------------------------------------------------

# Cornell Program of Computer Graphics, "Cornell Box Data": Lambertian
# reflectance of the box's three paints. Columns: wavelength (nm), white,
# green, red.
CORNELL_REFLECTANCE = """
400 0.343 0.092 0.040
404 0.445 0.096 0.046
408 0.551 0.098 0.048
412 0.624 0.097 0.053
416 0.665 0.098 0.049
420 0.687 0.095 0.050
424 0.708 0.095 0.053
428 0.723 0.097 0.055
432 0.715 0.095 0.057
436 0.710 0.094 0.056
440 0.745 0.097 0.059
444 0.758 0.098 0.057
448 0.739 0.096 0.061
452 0.767 0.101 0.061
456 0.777 0.103 0.060
460 0.765 0.104 0.062
464 0.751 0.107 0.062
468 0.745 0.109 0.062
472 0.748 0.112 0.061
476 0.729 0.115 0.062
480 0.745 0.125 0.060
484 0.757 0.140 0.059
488 0.753 0.160 0.057
492 0.750 0.187 0.058
496 0.746 0.229 0.058
500 0.747 0.285 0.058
504 0.735 0.343 0.056
508 0.732 0.390 0.055
512 0.739 0.435 0.056
516 0.734 0.464 0.059
520 0.725 0.472 0.057
524 0.721 0.476 0.055
528 0.733 0.481 0.059
532 0.725 0.462 0.059
536 0.732 0.447 0.058
540 0.743 0.441 0.059
544 0.744 0.426 0.061
548 0.748 0.406 0.061
552 0.728 0.373 0.063
556 0.716 0.347 0.063
560 0.733 0.337 0.067
564 0.726 0.314 0.068
568 0.713 0.285 0.072
572 0.740 0.277 0.080
576 0.754 0.266 0.090
580 0.764 0.250 0.099
584 0.752 0.230 0.124
588 0.736 0.207 0.154
592 0.734 0.186 0.192
596 0.741 0.171 0.255
600 0.740 0.160 0.287
604 0.732 0.148 0.349
608 0.745 0.141 0.402
612 0.755 0.136 0.443
616 0.751 0.130 0.487
620 0.744 0.126 0.513
624 0.731 0.123 0.558
628 0.733 0.121 0.584
632 0.744 0.122 0.620
636 0.731 0.119 0.606
640 0.712 0.114 0.609
644 0.708 0.115 0.651
648 0.729 0.117 0.612
652 0.730 0.117 0.610
656 0.727 0.118 0.650
660 0.707 0.120 0.638
664 0.703 0.122 0.627
668 0.729 0.128 0.620
672 0.750 0.132 0.630
676 0.760 0.139 0.628
680 0.751 0.144 0.642
684 0.739 0.146 0.639
688 0.724 0.150 0.657
692 0.730 0.152 0.639
696 0.740 0.157 0.635
700 0.737 0.159 0.642
"""

# Cornell Box Data: emission spectrum of the light. Columns: wavelength (nm),
# emission (published spectral values; the brief for this folder calls them
# W/(m^2 sr nm) spectral radiance -- not confirmed from the stored sources).
CORNELL_LIGHT = """
400 0.0
500 8.0
600 15.6
700 18.4
"""

# CIE 1931 2-degree standard colorimetric observer, 1 nm steps, 360-830 nm.
# Columns: wavelength (nm), xbar, ybar, zbar.
CIE1931_2DEG = """
360 0.0001299 3.917e-06 0.0006061
361 0.000145847 4.393581e-06 0.0006808792
362 0.0001638021 4.929604e-06 0.0007651456
363 0.0001840037 5.532136e-06 0.0008600124
364 0.0002066902 6.208245e-06 0.0009665928
365 0.0002321 6.965e-06 0.001086
366 0.000260728 7.813219e-06 0.001220586
367 0.000293075 8.767336e-06 0.001372729
368 0.000329388 9.839844e-06 0.001543579
369 0.000369914 1.104323e-05 0.001734286
370 0.0004149 1.239e-05 0.001946
371 0.0004641587 1.388641e-05 0.002177777
372 0.000518986 1.555728e-05 0.002435809
373 0.000581854 1.744296e-05 0.002731953
374 0.0006552347 1.958375e-05 0.003078064
375 0.0007416 2.202e-05 0.003486
376 0.0008450296 2.483965e-05 0.003975227
377 0.0009645268 2.804126e-05 0.00454088
378 0.001094949 3.153104e-05 0.00515832
379 0.001231154 3.521521e-05 0.005802907
380 0.001368 3.9e-05 0.006450001
381 0.00150205 4.28264e-05 0.007083216
382 0.001642328 4.69146e-05 0.007745488
383 0.001802382 5.15896e-05 0.008501152
384 0.001995757 5.71764e-05 0.009414544
385 0.002236 6.4e-05 0.01054999
386 0.002535385 7.234421e-05 0.0119658
387 0.002892603 8.221224e-05 0.01365587
388 0.003300829 9.350816e-05 0.01558805
389 0.003753236 0.0001061361 0.01773015
390 0.004243 0.00012 0.02005001
391 0.004762389 0.000134984 0.02251136
392 0.005330048 0.000151492 0.02520288
393 0.005978712 0.000170208 0.02827972
394 0.006741117 0.000191816 0.03189704
395 0.00765 0.000217 0.03621
396 0.008751373 0.0002469067 0.04143771
397 0.01002888 0.00028124 0.04750372
398 0.0114217 0.00031852 0.05411988
399 0.01286901 0.0003572667 0.06099803
400 0.01431 0.000396 0.06785001
401 0.01570443 0.0004337147 0.07448632
402 0.01714744 0.000473024 0.08136156
403 0.01878122 0.000517876 0.08915364
404 0.02074801 0.0005722187 0.09854048
405 0.02319 0.00064 0.1102
406 0.02620736 0.00072456 0.1246133
407 0.02978248 0.0008255 0.1417017
408 0.03388092 0.00094116 0.1613035
409 0.03846824 0.00106988 0.1832568
410 0.04351 0.00121 0.2074
411 0.0489956 0.001362091 0.2336921
412 0.0550226 0.001530752 0.2626114
413 0.0617188 0.001720368 0.2947746
414 0.069212 0.001935323 0.3307985
415 0.07763 0.00218 0.3713
416 0.08695811 0.0024548 0.4162091
417 0.09717672 0.002764 0.4654642
418 0.1084063 0.0031178 0.5196948
419 0.1207672 0.0035264 0.5795303
420 0.13438 0.004 0.6456
421 0.1493582 0.00454624 0.7184838
422 0.1653957 0.00515932 0.7967133
423 0.1819831 0.00582928 0.8778459
424 0.198611 0.00654616 0.959439
425 0.21477 0.0073 1.0390501
426 0.2301868 0.008086507 1.1153673
427 0.2448797 0.00890872 1.1884971
428 0.2587773 0.00976768 1.2581233
429 0.2718079 0.01066443 1.3239296
430 0.2839 0.0116 1.3856
431 0.2949438 0.01257317 1.4426352
432 0.3048965 0.01358272 1.4948035
433 0.3137873 0.01462968 1.5421903
434 0.3216454 0.01571509 1.5848807
435 0.3285 0.01684 1.62296
436 0.3343513 0.01800736 1.6564048
437 0.3392101 0.01921448 1.6852959
438 0.3431213 0.02045392 1.7098745
439 0.3461296 0.02171824 1.7303821
440 0.34828 0.023 1.74706
441 0.3495999 0.02429461 1.7600446
442 0.3501474 0.02561024 1.7696233
443 0.350013 0.02695857 1.7762637
444 0.349287 0.02835125 1.7804334
445 0.34806 0.0298 1.7826
446 0.3463733 0.03131083 1.7829682
447 0.3442624 0.03288368 1.7816998
448 0.3418088 0.03452112 1.7791982
449 0.3390941 0.03622571 1.7758671
450 0.3362 0.038 1.77211
451 0.3331977 0.03984667 1.7682589
452 0.3300411 0.041768 1.764039
453 0.3266357 0.043766 1.7589438
454 0.3228868 0.04584267 1.7524663
455 0.3187 0.048 1.7441
456 0.3140251 0.05024368 1.7335595
457 0.308884 0.05257304 1.7208581
458 0.3032904 0.05498056 1.7059369
459 0.2972579 0.05745872 1.6887372
460 0.2908 0.06 1.6692
461 0.2839701 0.06260197 1.6475287
462 0.2767214 0.06527752 1.6234127
463 0.2689178 0.06804208 1.5960223
464 0.2604227 0.07091109 1.564528
465 0.2511 0.0739 1.5281
466 0.2408475 0.077016 1.4861114
467 0.2298512 0.0802664 1.4395215
468 0.2184072 0.0836668 1.3898799
469 0.2068115 0.0872328 1.3387362
470 0.19536 0.09098 1.28764
471 0.1842136 0.09491755 1.2374223
472 0.1733273 0.09904584 1.1878243
473 0.1626881 0.1033674 1.1387611
474 0.1522833 0.1078846 1.090148
475 0.1421 0.1126 1.0419
476 0.1321786 0.117532 0.9941976
477 0.1225696 0.1226744 0.9473473
478 0.1132752 0.1279928 0.9014531
479 0.1042979 0.1334528 0.8566193
480 0.09564 0.13902 0.8129501
481 0.08729955 0.1446764 0.7705173
482 0.07930804 0.1504693 0.7294448
483 0.07171776 0.1564619 0.6899136
484 0.06458099 0.1627177 0.6521049
485 0.05795001 0.1693 0.6162
486 0.05186211 0.1762431 0.5823286
487 0.04628152 0.1835581 0.5504162
488 0.04115088 0.1912735 0.5203376
489 0.03641283 0.199418 0.4919673
490 0.03201 0.20802 0.46518
491 0.0279172 0.2171199 0.4399246
492 0.0241444 0.2267345 0.4161836
493 0.020687 0.2368571 0.3938822
494 0.0175404 0.2474812 0.3729459
495 0.0147 0.2586 0.3533
496 0.01216179 0.2701849 0.3348578
497 0.00991996 0.2822939 0.3175521
498 0.00796724 0.2950505 0.3013375
499 0.006296346 0.308578 0.2861686
500 0.0049 0.323 0.272
501 0.003777173 0.3384021 0.2588171
502 0.00294532 0.3546858 0.2464838
503 0.00242488 0.3716986 0.2347718
504 0.002236293 0.3892875 0.2234533
505 0.0024 0.4073 0.2123
506 0.00292552 0.4256299 0.2011692
507 0.00383656 0.4443096 0.1901196
508 0.00517484 0.4633944 0.1792254
509 0.00698208 0.4829395 0.1685608
510 0.0093 0.503 0.1582
511 0.01214949 0.5235693 0.1481383
512 0.01553588 0.544512 0.1383758
513 0.01947752 0.56569 0.1289942
514 0.02399277 0.5869653 0.1200751
515 0.0291 0.6082 0.1117
516 0.03481485 0.6293456 0.1039048
517 0.04112016 0.6503068 0.09666748
518 0.04798504 0.6708752 0.08998272
519 0.05537861 0.6908424 0.08384531
520 0.06327 0.71 0.07824999
521 0.07163501 0.7281852 0.07320899
522 0.08046224 0.7454636 0.06867816
523 0.08973996 0.7619694 0.06456784
524 0.09945645 0.7778368 0.06078835
525 0.1096 0.7932 0.05725001
526 0.1201674 0.8081104 0.05390435
527 0.1311145 0.8224962 0.05074664
528 0.1423679 0.8363068 0.04775276
529 0.1538542 0.8494916 0.04489859
530 0.1655 0.862 0.04216
531 0.1772571 0.8738108 0.03950728
532 0.18914 0.8849624 0.03693564
533 0.2011694 0.8954936 0.03445836
534 0.2133658 0.9054432 0.03208872
535 0.2257499 0.9148501 0.02984
536 0.2383209 0.9237348 0.02771181
537 0.2510668 0.9320924 0.02569444
538 0.2639922 0.9399226 0.02378716
539 0.2771017 0.9472252 0.02198925
540 0.2904 0.954 0.0203
541 0.3038912 0.9602561 0.01871805
542 0.3175726 0.9660074 0.01724036
543 0.3314384 0.9712606 0.01586364
544 0.3454828 0.9760225 0.01458461
545 0.3597 0.9803 0.0134
546 0.3740839 0.9840924 0.01230723
547 0.3886396 0.9874182 0.01130188
548 0.4033784 0.9903128 0.01037792
549 0.4183115 0.9928116 0.009529306
550 0.4334499 0.9949501 0.008749999
551 0.4487953 0.9967108 0.0080352
552 0.464336 0.9980983 0.0073816
553 0.480064 0.999112 0.0067854
554 0.4959713 0.9997482 0.0062428
555 0.5120501 1 0.005749999
556 0.5282959 0.9998567 0.0053036
557 0.5446916 0.9993046 0.0048998
558 0.5612094 0.9983255 0.0045342
559 0.5778215 0.9968987 0.0042024
560 0.5945 0.995 0.0039
561 0.6112209 0.9926005 0.0036232
562 0.6279758 0.9897426 0.0033706
563 0.6447602 0.9864444 0.0031414
564 0.6615697 0.9827241 0.0029348
565 0.6784 0.9786 0.002749999
566 0.6952392 0.9740837 0.0025852
567 0.7120586 0.9691712 0.0024386
568 0.7288284 0.9638568 0.0023094
569 0.7455188 0.9581349 0.0021968
570 0.7621 0.952 0.0021
571 0.7785432 0.9454504 0.002017733
572 0.7948256 0.9384992 0.0019482
573 0.8109264 0.9311628 0.0018898
574 0.8268248 0.9234576 0.001840933
575 0.8425 0.9154 0.0018
576 0.8579325 0.9070064 0.001766267
577 0.8730816 0.8982772 0.0017378
578 0.8878944 0.8892048 0.0017112
579 0.9023181 0.8797816 0.001683067
580 0.9163 0.87 0.001650001
581 0.9297995 0.8598613 0.001610133
582 0.9427984 0.849392 0.0015644
583 0.9552776 0.838622 0.0015136
584 0.9672179 0.8275813 0.001458533
585 0.9786 0.8163 0.0014
586 0.9893856 0.8047947 0.001336667
587 0.9995488 0.793082 0.00127
588 1.0090892 0.781192 0.001205
589 1.0180064 0.7691547 0.001146667
590 1.0263 0.757 0.0011
591 1.0339827 0.7447541 0.0010688
592 1.040986 0.7324224 0.0010494
593 1.047188 0.7200036 0.0010356
594 1.0524667 0.7074965 0.0010212
595 1.0567 0.6949 0.001
596 1.0597944 0.6822192 0.00096864
597 1.0617992 0.6694716 0.00092992
598 1.0628068 0.6566744 0.00088688
599 1.0629096 0.6438448 0.00084256
600 1.0622 0.631 0.0008
601 1.0607352 0.6181555 0.00076096
602 1.0584436 0.6053144 0.00072368
603 1.0552244 0.5924756 0.00068592
604 1.0509768 0.5796379 0.00064544
605 1.0456 0.5668 0.0006
606 1.0390369 0.5539611 0.0005478667
607 1.0313608 0.5411372 0.0004916
608 1.0226662 0.5283528 0.0004354
609 1.0130477 0.5156323 0.0003834667
610 1.0026 0.503 0.00034
611 0.9913675 0.4904688 0.0003072533
612 0.9793314 0.4780304 0.00028316
613 0.9664916 0.4656776 0.00026544
614 0.9528479 0.4534032 0.0002518133
615 0.9384 0.4412 0.00024
616 0.923194 0.42908 0.0002295467
617 0.907244 0.417036 0.00022064
618 0.890502 0.405032 0.00021196
619 0.87292 0.393032 0.0002021867
620 0.8544499 0.381 0.00019
621 0.835084 0.3689184 0.0001742133
622 0.814946 0.3568272 0.00015564
623 0.794186 0.3447768 0.00013596
624 0.772954 0.3328176 0.0001168533
625 0.7514 0.321 0.0001
626 0.7295836 0.3093381 8.613333e-05
627 0.7075888 0.2978504 7.46e-05
628 0.6856022 0.2865936 6.5e-05
629 0.6638104 0.2756245 5.693333e-05
630 0.6424 0.265 4.999999e-05
631 0.6215149 0.2547632 4.416e-05
632 0.6011138 0.2448896 3.948e-05
633 0.5811052 0.2353344 3.572e-05
634 0.5613977 0.2260528 3.264e-05
635 0.5419 0.217 3e-05
636 0.5225995 0.2081616 2.765333e-05
637 0.5035464 0.1995488 2.556e-05
638 0.4847436 0.1911552 2.364e-05
639 0.4661939 0.1829744 2.181333e-05
640 0.4479 0.175 2e-05
641 0.4298613 0.1672235 1.813333e-05
642 0.412098 0.1596464 1.62e-05
643 0.394644 0.1522776 1.42e-05
644 0.3775333 0.1451259 1.213333e-05
645 0.3608 0.1382 1e-05
646 0.3444563 0.1315003 7.733333e-06
647 0.3285168 0.1250248 5.4e-06
648 0.3130192 0.1187792 3.2e-06
649 0.2980011 0.1127691 1.333333e-06
650 0.2835 0.107 0
651 0.2695448 0.1014762 0
652 0.2561184 0.09618864 0
653 0.2431896 0.09112296 0
654 0.2307272 0.08626485 0
655 0.2187 0.0816 0
656 0.2070971 0.07712064 0
657 0.1959232 0.07282552 0
658 0.1851708 0.06871008 0
659 0.1748323 0.06476976 0
660 0.1649 0.061 0
661 0.1553667 0.05739621 0
662 0.14623 0.05395504 0
663 0.13749 0.05067376 0
664 0.1291467 0.04754965 0
665 0.1212 0.04458 0
666 0.1136397 0.04175872 0
667 0.106465 0.03908496 0
668 0.09969044 0.03656384 0
669 0.09333061 0.03420048 0
670 0.0874 0.032 0
671 0.08190096 0.02996261 0
672 0.07680428 0.02807664 0
673 0.07207712 0.02632936 0
674 0.06768664 0.02470805 0
675 0.0636 0.0232 0
676 0.05980685 0.02180077 0
677 0.05628216 0.02050112 0
678 0.05297104 0.01928108 0
679 0.04981861 0.01812069 0
680 0.04677 0.017 0
681 0.04378405 0.01590379 0
682 0.04087536 0.01483718 0
683 0.03807264 0.01381068 0
684 0.03540461 0.01283478 0
685 0.0329 0.01192 0
686 0.03056419 0.01106831 0
687 0.02838056 0.01027339 0
688 0.02634484 0.009533311 0
689 0.02445275 0.008846157 0
690 0.0227 0.00821 0
691 0.02108429 0.007623781 0
692 0.01959988 0.007085424 0
693 0.01823732 0.006591476 0
694 0.01698717 0.006138485 0
695 0.01584 0.005723 0
696 0.01479064 0.005343059 0
697 0.01383132 0.004995796 0
698 0.01294868 0.004676404 0
699 0.0121292 0.004380075 0
700 0.01135916 0.004102 0
701 0.01062935 0.003838453 0
702 0.009938846 0.003589099 0
703 0.009288422 0.003354219 0
704 0.008678854 0.003134093 0
705 0.008110916 0.002929 0
706 0.007582388 0.002738139 0
707 0.007088746 0.002559876 0
708 0.006627313 0.002393244 0
709 0.006195408 0.002237275 0
710 0.005790346 0.002091 0
711 0.005409826 0.001953587 0
712 0.005052583 0.00182458 0
713 0.004717512 0.00170358 0
714 0.004403507 0.001590187 0
715 0.004109457 0.001484 0
716 0.003833913 0.001384496 0
717 0.003575748 0.001291268 0
718 0.003334342 0.001204092 0
719 0.003109075 0.001122744 0
720 0.002899327 0.001047 0
721 0.002704348 0.0009765896 0
722 0.00252302 0.0009111088 0
723 0.002354168 0.0008501332 0
724 0.002196616 0.0007932384 0
725 0.00204919 0.00074 0
726 0.00191096 0.0006900827 0
727 0.001781438 0.00064331 0
728 0.00166011 0.000599496 0
729 0.001546459 0.0005584547 0
730 0.001439971 0.00052 0
731 0.001340042 0.0004839136 0
732 0.001246275 0.0004500528 0
733 0.001158471 0.0004183452 0
734 0.00107643 0.0003887184 0
735 0.0009999493 0.0003611 0
736 0.0009287358 0.0003353835 0
737 0.0008624332 0.0003114404 0
738 0.0008007503 0.0002891656 0
739 0.000743396 0.0002684539 0
740 0.0006900786 0.0002492 0
741 0.0006405156 0.0002313019 0
742 0.0005945021 0.0002146856 0
743 0.0005518646 0.0001992884 0
744 0.000512429 0.0001850475 0
745 0.0004760213 0.0001719 0
746 0.0004424536 0.0001597781 0
747 0.0004115117 0.0001486044 0
748 0.0003829814 0.0001383016 0
749 0.0003566491 0.0001287925 0
750 0.0003323011 0.00012 0
751 0.0003097586 0.0001118595 0
752 0.0002888871 0.0001043224 0
753 0.0002695394 9.73356e-05 0
754 0.0002515682 9.084587e-05 0
755 0.0002348261 8.48e-05 0
756 0.000219171 7.914667e-05 0
757 0.0002045258 7.3858e-05 0
758 0.0001908405 6.8916e-05 0
759 0.0001780654 6.430267e-05 0
760 0.0001661505 6e-05 0
761 0.0001550236 5.598187e-05 0
762 0.0001446219 5.22256e-05 0
763 0.0001349098 4.87184e-05 0
764 0.000125852 4.544747e-05 0
765 0.000117413 4.24e-05 0
766 0.0001095515 3.956104e-05 0
767 0.0001022245 3.691512e-05 0
768 9.539445e-05 3.444868e-05 0
769 8.90239e-05 3.214816e-05 0
770 8.307527e-05 3e-05 0
771 7.751269e-05 2.799125e-05 0
772 7.231304e-05 2.611356e-05 0
773 6.745778e-05 2.436024e-05 0
774 6.292844e-05 2.272461e-05 0
775 5.870652e-05 2.12e-05 0
776 5.477028e-05 1.977855e-05 0
777 5.109918e-05 1.845285e-05 0
778 4.767654e-05 1.721687e-05 0
779 4.448567e-05 1.606459e-05 0
780 4.150994e-05 1.499e-05 0
781 3.873324e-05 1.398728e-05 0
782 3.614203e-05 1.305155e-05 0
783 3.372352e-05 1.217818e-05 0
784 3.146487e-05 1.136254e-05 0
785 2.935326e-05 1.06e-05 0
786 2.737573e-05 9.885877e-06 0
787 2.552433e-05 9.217304e-06 0
788 2.379376e-05 8.592362e-06 0
789 2.21787e-05 8.009133e-06 0
790 2.067383e-05 7.4657e-06 0
791 1.927226e-05 6.959567e-06 0
792 1.79664e-05 6.487995e-06 0
793 1.674991e-05 6.048699e-06 0
794 1.561648e-05 5.639396e-06 0
795 1.455977e-05 5.2578e-06 0
796 1.357387e-05 4.901771e-06 0
797 1.265436e-05 4.56972e-06 0
798 1.179723e-05 4.260194e-06 0
799 1.099844e-05 3.971739e-06 0
800 1.025398e-05 3.7029e-06 0
801 9.559646e-06 3.452163e-06 0
802 8.912044e-06 3.218302e-06 0
803 8.308358e-06 3.0003e-06 0
804 7.745769e-06 2.797139e-06 0
805 7.221456e-06 2.6078e-06 0
806 6.732475e-06 2.43122e-06 0
807 6.276423e-06 2.266531e-06 0
808 5.851304e-06 2.113013e-06 0
809 5.455118e-06 1.969943e-06 0
810 5.085868e-06 1.8366e-06 0
811 4.741466e-06 1.71223e-06 0
812 4.420236e-06 1.596228e-06 0
813 4.120783e-06 1.48809e-06 0
814 3.841716e-06 1.387314e-06 0
815 3.581652e-06 1.2934e-06 0
816 3.339127e-06 1.20582e-06 0
817 3.112949e-06 1.124143e-06 0
818 2.902121e-06 1.048009e-06 0
819 2.705645e-06 9.770578e-07 0
820 2.522525e-06 9.1093e-07 0
821 2.351726e-06 8.492513e-07 0
822 2.192415e-06 7.917212e-07 0
823 2.043902e-06 7.380904e-07 0
824 1.905497e-06 6.881098e-07 0
825 1.776509e-06 6.4153e-07 0
826 1.656215e-06 5.980895e-07 0
827 1.544022e-06 5.575746e-07 0
828 1.43944e-06 5.19808e-07 0
829 1.341977e-06 4.846123e-07 0
830 1.251141e-06 4.5181e-07 0
"""

# Sums of the 1 nm CIE 1931 table over 360-830 nm (checksums used to confirm
# the transcription above; see README.md).
CIE1931_SUM_CHECK = (106.865469489595, 106.856917101172, 106.892251278636)

# Rec. ITU-R BT.709 / IEC 61966-2-1 (sRGB) chromaticities: red, green, blue
# primaries and the D65 white point, as CIE 1931 (x, y).
SRGB_PRIMARIES_XY = ((0.64, 0.33), (0.30, 0.60), (0.15, 0.06))
D65_WHITE_XY = (0.3127, 0.3290)

# The four-decimal XYZ -> linear sRGB matrix printed in IEC 61966-2-1; only used
# to confirm the matrix derived from the chromaticities above.
IEC_XYZ_TO_SRGB = (
    (3.2406, -1.5372, -0.4986),
    (-0.9689, 1.8758, 0.0415),
    (0.0557, -0.2040, 1.0570),
)

# Maximum luminous efficacy of photopic vision (lm/W), for the informative
# luminance figure only.
K_M = 683.0

LAMBDA_MIN = 400
LAMBDA_MAX = 700
LAMBDA_STEP = 1


# ---------------------------------------------------------------------------
# Small helpers
# ---------------------------------------------------------------------------

def parse_rows(text, columns):
    """Whitespace separated numeric rows -> list of tuples of floats."""
    rows = []
    for line in text.strip().splitlines():
        fields = line.split()
        if len(fields) != columns:
            raise ValueError("expected %d columns in %r" % (columns, line))
        rows.append(tuple(float(f) for f in fields))
    return rows


class Tabulated:
    """A sampled function of wavelength, linear between samples, zero outside."""

    def __init__(self, wavelengths, values):
        if len(wavelengths) != len(values) or len(wavelengths) < 2:
            raise ValueError("bad table")
        for a, b in zip(wavelengths, wavelengths[1:]):
            if not b > a:
                raise ValueError("wavelengths must increase")
        self.wl = list(wavelengths)
        self.val = list(values)

    def __call__(self, lam):
        wl = self.wl
        if lam < wl[0] or lam > wl[-1]:
            return 0.0
        # binary search for the interval [wl[i], wl[i+1]] holding lam
        lo, hi = 0, len(wl) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if wl[mid] <= lam:
                lo = mid
            else:
                hi = mid
        t = (lam - wl[lo]) / (wl[hi] - wl[lo])
        return self.val[lo] + t * (self.val[hi] - self.val[lo])


def grid():
    return list(range(LAMBDA_MIN, LAMBDA_MAX + 1, LAMBDA_STEP))


def trapezoid(samples, step):
    """Trapezoidal rule for equally spaced samples."""
    if len(samples) < 2:
        return 0.0
    return step * (sum(samples) - 0.5 * (samples[0] + samples[-1]))


def mat_vec(m, v):
    return [sum(m[r][c] * v[c] for c in range(3)) for r in range(3)]


def mat_inverse(m):
    (a, b, c), (d, e, f), (g, h, i) = m
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    if abs(det) < 1e-300:
        raise ValueError("singular matrix")
    adj = (
        (e * i - f * h, c * h - b * i, b * f - c * e),
        (f * g - d * i, a * i - c * g, c * d - a * f),
        (d * h - e * g, b * g - a * h, a * e - b * d),
    )
    return [[adj[r][k] / det for k in range(3)] for r in range(3)]


def xy_to_XYZ(x, y):
    """Chromaticity (x, y) -> XYZ with Y = 1."""
    return [x / y, 1.0, (1.0 - x - y) / y]


def xyz_to_srgb_matrix():
    """XYZ -> linear sRGB, from the primaries and white point.

    The columns of the RGB -> XYZ matrix are the primaries' XYZ, each scaled so
    that RGB = (1, 1, 1) lands on the white point with Y = 1.
    """
    prim = [xy_to_XYZ(x, y) for x, y in SRGB_PRIMARIES_XY]
    p = [[prim[c][r] for c in range(3)] for r in range(3)]   # columns = primaries
    scale = mat_vec(mat_inverse(p), xy_to_XYZ(*D65_WHITE_XY))
    rgb_to_xyz = [[p[r][c] * scale[c] for c in range(3)] for r in range(3)]
    return mat_inverse(rgb_to_xyz)


# ---------------------------------------------------------------------------
# The data as functions of wavelength
# ---------------------------------------------------------------------------

def load_tables():
    refl = parse_rows(CORNELL_REFLECTANCE, 4)
    wl = [r[0] for r in refl]
    expected = [400.0 + 4.0 * k for k in range(76)]
    if wl != expected:
        raise ValueError("reflectance table is not 400..700 nm in 4 nm steps")
    surfaces = {
        "white": Tabulated(wl, [r[1] for r in refl]),
        "green": Tabulated(wl, [r[2] for r in refl]),
        "red": Tabulated(wl, [r[3] for r in refl]),
    }
    light_rows = parse_rows(CORNELL_LIGHT, 2)
    light = Tabulated([r[0] for r in light_rows], [r[1] for r in light_rows])

    cie = parse_rows(CIE1931_2DEG, 4)
    cie_wl = [r[0] for r in cie]
    if cie_wl != [360.0 + k for k in range(471)]:
        raise ValueError("CIE table is not 360..830 nm in 1 nm steps")
    for k, expect in enumerate(CIE1931_SUM_CHECK):
        got = sum(r[k + 1] for r in cie)
        if abs(got - expect) > 1e-9:
            raise ValueError("CIE column %d sums to %.12f, expected %.12f"
                             % (k, got, expect))
    cmf = [Tabulated(cie_wl, [r[k + 1] for r in cie]) for k in range(3)]
    ybar_full = trapezoid([r[2] for r in cie], 1.0)
    return surfaces, light, cmf, ybar_full


def tristimulus(spectrum, cmf):
    """integral(spectrum * cbar) over the grid, for cbar = xbar, ybar, zbar."""
    lams = grid()
    s = [spectrum(l) for l in lams]
    return [trapezoid([s[i] * c(l) for i, l in enumerate(lams)], LAMBDA_STEP)
            for c in cmf]


# ---------------------------------------------------------------------------
# The conversion
# ---------------------------------------------------------------------------

def compute():
    surfaces, light, cmf, ybar_full = load_tables()
    m = xyz_to_srgb_matrix()

    light_xyz = tristimulus(light, cmf)        # integral(E cbar)
    e_y = light_xyz[1]                         # integral(E ybar)
    light_rgb_y1 = mat_vec(m, [v / e_y for v in light_xyz])

    def under_lamp(refl):
        """(XYZ, linear sRGB) of the light reflected by refl, lamp Y = 1."""
        xyz = [v / e_y for v in tristimulus(lambda l: refl(l) * light(l), cmf)]
        return xyz, mat_vec(m, xyz)

    def balance(rgb):
        return [rgb[k] / light_rgb_y1[k] for k in range(3)]

    result = {"matrix": m, "surfaces": {}, "ybar_full": ybar_full}
    for name, refl in surfaces.items():
        xyz, under_light = under_lamp(refl)
        balanced = balance(under_light)
        # For comparison only: equal-energy illuminant, no white balance.
        xyz_e = tristimulus(refl, cmf)
        equal_energy = mat_vec(m, [v / ybar_full for v in xyz_e])
        result["surfaces"][name] = {
            "balanced": balanced,
            "under_light": under_light,
            "equal_energy": equal_energy,
            "Y_under_light": xyz[1],
        }

    # The lamp itself.  Raw: X = integral(E xbar) / integral(ybar), with the
    # ybar integral over the CIE table's whole range, so that a flat spectrum
    # of value c gives Y = c: the RGB is in the published spectral units.
    light_raw = mat_vec(m, [v / ybar_full for v in light_xyz])
    result["light_radiance"] = light_raw
    result["light_radiance_y1"] = light_rgb_y1
    result["light_Y_raw"] = e_y / ybar_full
    result["light_luminance_cd_m2"] = K_M * e_y   # if E is W/(m^2 sr nm)
    result["light_xy"] = (light_xyz[0] / sum(light_xyz),
                          light_xyz[1] / sum(light_xyz))

    # Self-checks of the conversion itself.
    white_ref = mat_vec(m, xy_to_XYZ(*D65_WHITE_XY))
    if max(abs(v - 1.0) for v in white_ref) > 1e-12:
        raise AssertionError("matrix does not map D65 to RGB (1, 1, 1)")
    iec_diff = max(abs(m[r][c] - IEC_XYZ_TO_SRGB[r][c])
                   for r in range(3) for c in range(3))
    if iec_diff > 1e-3:
        raise AssertionError("derived matrix disagrees with IEC 61966-2-1")
    result["iec_matrix_max_diff"] = iec_diff
    for k_grey in (1.0, 0.5):
        grey = balance(under_lamp(lambda l, k=k_grey: k)[1])
        if max(abs(v - k_grey) for v in grey) > 1e-12:
            raise AssertionError("white balance does not map R = k to (k, k, k)")
    return result


def fmt(v):
    return " ".join("%9.4f" % x for x in v)


def colours_of(res):
    """What colours.json holds: the balanced reflectances and the lamp's radiance, rounded."""
    out = {name: [round(v, 6) for v in res["surfaces"][name]["balanced"]]
           for name in ("white", "red", "green")}
    out["light_radiance"] = [round(v, 6) for v in res["light_radiance"]]
    out["light_radiance_y1"] = [round(v, 6) for v in res["light_radiance_y1"]]
    return out


def check(scenes):
    """colours.json against the spectra, and the scenes' colours against colours.json."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "colours.json")
    with open(path) as f:
        stored = json.load(f)
    wanted = colours_of(compute())
    failures = ["%s: %s is %s, the spectra give %s" % (path, key, stored.get(key), value)
                for key, value in wanted.items() if stored.get(key) != value]
    surfaces = [stored[name] for name in ("white", "red", "green")]
    for scene in scenes:
        with open(scene) as f:
            description = json.load(f)
        for k, obj in enumerate(description.get("objects", [])):
            diffuse = obj.get("material", {}).get("diffuse")
            if diffuse not in surfaces:
                failures.append("%s: objects[%d].material.diffuse %s is none of the box's surfaces"
                                % (scene, k, diffuse))
        for k, light in enumerate(description.get("lights", [])):
            if light.get("diffuse") != stored["light_radiance"]:
                failures.append("%s: lights[%d].diffuse %s is not the lamp's radiance %s"
                                % (scene, k, light.get("diffuse"), stored["light_radiance"]))
    for failure in failures:
        print("FAIL " + failure)
    if not failures:
        print("colours.json is the spectra's; %d scene(s) use its colours" % len(scenes))
    return 1 if failures else 0


def main():
    if sys.argv[1:2] == ["--check"]:
        return check(sys.argv[2:])
    res = compute()
    m = res["matrix"]
    print("XYZ -> linear sRGB (from Rec. 709 primaries, D65 white):")
    for row in m:
        print("   " + " ".join("%+.7f" % x for x in row))
    print("   largest difference from the IEC 61966-2-1 four-decimal matrix: %.1e"
          % res["iec_matrix_max_diff"])
    print()
    print("Diffuse reflectance as linear sRGB, white-balanced to the lamp")
    print("(each channel divided by the lamp's own RGB; R = 1 gives 1, 1, 1):")
    print("%-8s %9s %9s %9s   %s" % ("surface", "R", "G", "B", "Y under lamp"))
    for name in ("white", "red", "green"):
        s = res["surfaces"][name]
        print("%-8s %s   %.4f" % (name, fmt(s["balanced"]), s["Y_under_light"]))
    print()
    print("For comparison only (not written to colours.json):")
    print("  reflected colour under the lamp, no white balance (lamp Y = 1):")
    for name in ("white", "red", "green"):
        print("    %-6s %s" % (name, fmt(res["surfaces"][name]["under_light"])))
    print("  equal-energy illuminant, no white balance (reflectance alone):")
    for name in ("white", "red", "green"):
        print("    %-6s %s" % (name, fmt(res["surfaces"][name]["equal_energy"])))
    print()
    print("Lamp:")
    print("  light_radiance     %s   (linear sRGB, published spectral units;"
          " Y = %.4f)" % (fmt(res["light_radiance"]), res["light_Y_raw"]))
    print("  light_radiance_y1  %s   (same colour scaled to Y = 1)"
          % fmt(res["light_radiance_y1"]))
    print("  chromaticity x, y  %.4f %.4f" % res["light_xy"])
    print("  luminance %.0f cd/m^2 if the table is in W/(m^2 sr nm)"
          % res["light_luminance_cd_m2"])

    out = colours_of(res)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "colours.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=2)
        f.write("\n")
    print()
    print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main())

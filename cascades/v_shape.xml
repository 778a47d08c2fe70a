<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>16</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.2453495264053345</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 187 -0.15143752098083496</internalNodes>
          <leafValues>0.7555555701255798 -0.29672446846961975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.008545786142349243</internalNodes>
          <leafValues>0.41951948404312134 -0.338145911693573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 570 -0.003959439694881439</internalNodes>
          <leafValues>0.5264665484428406 -0.1933056265115738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 -0.004346415400505066</internalNodes>
          <leafValues>0.558915376663208 -0.2616749107837677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 0.007450178265571594</internalNodes>
          <leafValues>-0.1675652265548706 0.5435994267463684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 0.00422261655330658</internalNodes>
          <leafValues>-0.1613004207611084 0.46227169036865234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 639 0.0026409775018692017</internalNodes>
          <leafValues>-0.20936326682567596 0.4603723883628845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.004217755049467087</internalNodes>
          <leafValues>0.4797234833240509 -0.1377098113298416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.28297168016433716</internalNodes>
          <leafValues>0.8549885153770447 -0.09310617297887802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 -0.003228839486837387</internalNodes>
          <leafValues>0.4035041034221649 -0.15136106312274933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 0.003458179533481598</internalNodes>
          <leafValues>-0.16793043911457062 0.46903741359710693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 554 0.06501385569572449</internalNodes>
          <leafValues>-0.14412792026996613 0.32437148690223694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.04452678561210632</internalNodes>
          <leafValues>0.3260132372379303 -0.19534769654273987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.025224879384040833</internalNodes>
          <leafValues>-0.15394248068332672 0.3793312609195709</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 0.054981499910354614</internalNodes>
          <leafValues>0.08430468291044235 -0.8568085432052612</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.2944495677947998</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 145 -0.19770658016204834</internalNodes>
          <leafValues>0.8733572363853455 -0.15806321799755096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 -0.08971133828163147</internalNodes>
          <leafValues>0.5370778441429138 -0.12242826819419861</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 0.004616677761077881</internalNodes>
          <leafValues>-0.15945373475551605 0.4929323196411133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 -0.006178643554449081</internalNodes>
          <leafValues>0.512864887714386 -0.23516573011875153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 -0.0027450360357761383</internalNodes>
          <leafValues>0.42028677463531494 -0.18850266933441162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.016215145587921143</internalNodes>
          <leafValues>0.2641408145427704 -0.2843567728996277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.0014824401587247849</internalNodes>
          <leafValues>-0.14454831182956696 0.4527764320373535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 499 -0.18439413607120514</internalNodes>
          <leafValues>-0.7484251260757446 0.0876273661851883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 612 0.003041408956050873</internalNodes>
          <leafValues>-0.12256468832492828 0.4555443227291107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.0019180402159690857</internalNodes>
          <leafValues>0.42698782682418823 -0.16689468920230865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 712 0.032436683773994446</internalNodes>
          <leafValues>-0.21205763518810272 0.2885662615299225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 -0.0007155286148190498</internalNodes>
          <leafValues>0.3927292227745056 -0.13155066967010498</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 608 -0.0007817470468580723</internalNodes>
          <leafValues>0.4035552144050598 -0.11832065880298615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 -0.004898734390735626</internalNodes>
          <leafValues>0.17194674909114838 -0.33326470851898193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.0033231154084205627</internalNodes>
          <leafValues>0.24000374972820282 -0.21993491053581238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 773 -0.006655871868133545</internalNodes>
          <leafValues>0.4759877324104309 -0.1098320409655571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 535 0.0007980703376233578</internalNodes>
          <leafValues>-0.10169634968042374 0.40713590383529663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 767 0.0008988701738417149</internalNodes>
          <leafValues>-0.0869610458612442 0.42048853635787964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.045544907450675964</internalNodes>
          <leafValues>-0.08242232352495193 0.5129982829093933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.16894423961639404</internalNodes>
          <leafValues>0.04545285925269127 -0.8593171238899231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 526 0.0032696686685085297</internalNodes>
          <leafValues>-0.14269879460334778 0.33865225315093994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 -0.0019243266433477402</internalNodes>
          <leafValues>0.37813836336135864 -0.14498373866081238</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.0784324407577515</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 185 -0.2693604528903961</internalNodes>
          <leafValues>0.7544554471969604 -0.18314702808856964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 582 -0.03586021065711975</internalNodes>
          <leafValues>0.26202836632728577 -0.2671031951904297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 545 0.004913996905088425</internalNodes>
          <leafValues>-0.1559169441461563 0.43049103021621704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 555 -0.0027502086013555527</internalNodes>
          <leafValues>0.47556039690971375 -0.2327788919210434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.010612979531288147</internalNodes>
          <leafValues>-0.14832939207553864 0.3500819504261017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 -0.0034265201538801193</internalNodes>
          <leafValues>0.422176718711853 -0.13038556277751923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 0.011459246277809143</internalNodes>
          <leafValues>-0.1034976914525032 0.4363698959350586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 0.0037855077534914017</internalNodes>
          <leafValues>-0.1383204162120819 0.3495490252971649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 736 -0.026526711881160736</internalNodes>
          <leafValues>-0.6414996981620789 0.08847051858901978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 -0.07953312993049622</internalNodes>
          <leafValues>-0.857987642288208 0.03894215077161789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 0.02509261667728424</internalNodes>
          <leafValues>-0.17599301040172577 0.22386959195137024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 643 -0.07680197060108185</internalNodes>
          <leafValues>0.4756965637207031 -0.11467474699020386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 0.003809874877333641</internalNodes>
          <leafValues>-0.07781732082366943 0.3733024299144745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 803 0.002521371468901634</internalNodes>
          <leafValues>0.11859692633152008 -0.32119789719581604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.0638245940208435</internalNodes>
          <leafValues>0.06444736570119858 -0.4471990764141083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 -0.023469142615795135</internalNodes>
          <leafValues>-0.39140474796295166 0.08128590136766434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 -0.000805106945335865</internalNodes>
          <leafValues>0.2671058773994446 -0.14942127466201782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.015063498169183731</internalNodes>
          <leafValues>0.28118619322776794 -0.14348118007183075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.03262433409690857</internalNodes>
          <leafValues>-0.1487567275762558 0.3319929540157318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 652 -0.00386260449886322</internalNodes>
          <leafValues>0.28389972448349 -0.11562579870223999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 593 0.028026700019836426</internalNodes>
          <leafValues>0.07210097461938858 -0.4917644262313843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.006331626325845718</internalNodes>
          <leafValues>0.3179849684238434 -0.11367233097553253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 0.002847626805305481</internalNodes>
          <leafValues>-0.1438235640525818 0.23441344499588013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 -0.0008042436093091965</internalNodes>
          <leafValues>0.24936729669570923 -0.1522068977355957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 840 -0.0023952145129442215</internalNodes>
          <leafValues>-0.4278407692909241 0.08915895968675613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.19190891087055206</internalNodes>
          <leafValues>-0.8940141797065735 0.03164926543831825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 -0.0050918832421302795</internalNodes>
          <leafValues>0.3409082889556885 -0.09803477674722672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 551 0.0037800781428813934</internalNodes>
          <leafValues>0.07063394784927368 -0.5131996273994446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.007644280791282654</internalNodes>
          <leafValues>-0.15439020097255707 0.2106107622385025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 655 -0.0831652581691742</internalNodes>
          <leafValues>0.3150493800640106 -0.10807310044765472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 738 0.0017217323184013367</internalNodes>
          <leafValues>-0.1289852261543274 0.3019122779369354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 0.09611758589744568</internalNodes>
          <leafValues>0.08289964497089386 -0.45200011134147644</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.112977147102356</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 89 -0.2488635778427124</internalNodes>
          <leafValues>0.7113401889801025 -0.14961960911750793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 629 0.007162198424339294</internalNodes>
          <leafValues>-0.15352943539619446 0.3573358356952667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.04521152377128601</internalNodes>
          <leafValues>-0.10383694618940353 0.42494162917137146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 610 0.002875860780477524</internalNodes>
          <leafValues>-0.13577960431575775 0.408159464597702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 607 -0.0013153329491615295</internalNodes>
          <leafValues>0.40244418382644653 -0.11341559886932373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.011000667698681355</internalNodes>
          <leafValues>-0.7184203267097473 0.05610569193959236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 -0.010041933506727219</internalNodes>
          <leafValues>0.48314744234085083 -0.09452829509973526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 568 -0.005558133125305176</internalNodes>
          <leafValues>0.38051101565361023 -0.1252286583185196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.001445326954126358</internalNodes>
          <leafValues>0.35218268632888794 -0.14812181890010834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 503 0.027056828141212463</internalNodes>
          <leafValues>0.08452312648296356 -0.6337321400642395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.04443401098251343</internalNodes>
          <leafValues>0.1137801930308342 -0.33348456025123596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 816 -0.002870861440896988</internalNodes>
          <leafValues>-0.3309510052204132 0.11836349219083786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.20896659791469574</internalNodes>
          <leafValues>-0.8916555643081665 0.03876664489507675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 699 0.0077348388731479645</internalNodes>
          <leafValues>-0.07659073919057846 0.4787883162498474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 0.04385024309158325</internalNodes>
          <leafValues>-0.14199993014335632 0.2259664088487625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.11047548800706863</internalNodes>
          <leafValues>-0.7385367751121521 0.04370531439781189</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 642 -0.0026802197098731995</internalNodes>
          <leafValues>0.2187289297580719 -0.15285533666610718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 -0.007810086011886597</internalNodes>
          <leafValues>0.3184979259967804 -0.11063417047262192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.046155475080013275</internalNodes>
          <leafValues>-0.6170503497123718 0.04682861268520355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.04205936938524246</internalNodes>
          <leafValues>-0.5162100195884705 0.05541210621595383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.05122804641723633</internalNodes>
          <leafValues>0.30670255422592163 -0.1048143208026886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.04799087345600128</internalNodes>
          <leafValues>-0.08514051884412766 0.40411505103111267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 498 -0.03403036296367645</internalNodes>
          <leafValues>0.3742939829826355 -0.08377501368522644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.0544910803437233</internalNodes>
          <leafValues>-0.44085532426834106 0.06378429383039474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.003217250108718872</internalNodes>
          <leafValues>-0.24289670586585999 0.11121153831481934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 -0.0027940645813941956</internalNodes>
          <leafValues>0.17370302975177765 -0.1583957076072693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.030976347625255585</internalNodes>
          <leafValues>0.04759954661130905 -0.5464711785316467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 603 0.0024910680949687958</internalNodes>
          <leafValues>-0.10113076120615005 0.321349561214447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.0874280259013176</internalNodes>
          <leafValues>-0.7396261096000671 0.04288221523165703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 0.004099790006875992</internalNodes>
          <leafValues>-0.12540940940380096 0.27176567912101746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 -0.0009444383904337883</internalNodes>
          <leafValues>0.2672896087169647 -0.09949629753828049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 -0.009491942822933197</internalNodes>
          <leafValues>0.18620319664478302 -0.15302233397960663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.03886730968952179</internalNodes>
          <leafValues>-0.10213924199342728 0.32072585821151733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 -0.06115180253982544</internalNodes>
          <leafValues>-0.7398393750190735 0.038777273148298264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 798 -0.0009388644248247147</internalNodes>
          <leafValues>-0.23083364963531494 0.09238040447235107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 620 -0.0007720347493886948</internalNodes>
          <leafValues>0.2262595295906067 -0.10048414766788483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 0.00322926789522171</internalNodes>
          <leafValues>-0.08694396167993546 0.30323830246925354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.006597701460123062</internalNodes>
          <leafValues>0.03648469224572182 -0.7015424966812134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.0073136091232299805</internalNodes>
          <leafValues>0.09717421233654022 -0.25467124581336975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.003872748464345932</internalNodes>
          <leafValues>-0.09458688646554947 0.2834932506084442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.007549222558736801</internalNodes>
          <leafValues>0.26774775981903076 -0.11256331205368042</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.1096127033233643</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 663 0.10233619809150696</internalNodes>
          <leafValues>-0.24528302252292633 0.5630252361297607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.1466274857521057</internalNodes>
          <leafValues>0.3579217791557312 -0.167884960770607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 -0.01112770289182663</internalNodes>
          <leafValues>-0.4368051588535309 0.10749611258506775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.15343798696994781</internalNodes>
          <leafValues>-0.6633651256561279 0.0638255849480629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 0.011276781558990479</internalNodes>
          <leafValues>-0.11851738393306732 0.3612152636051178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 -0.00886555202305317</internalNodes>
          <leafValues>0.44354838132858276 -0.14103344082832336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 0.004252616316080093</internalNodes>
          <leafValues>-0.14022336900234222 0.3026581108570099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.10802048444747925</internalNodes>
          <leafValues>0.19531385600566864 -0.19995765388011932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 761 -0.014824077486991882</internalNodes>
          <leafValues>0.2587365508079529 -0.16628418862819672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 0.0008077379316091537</internalNodes>
          <leafValues>-0.14213348925113678 0.25672802329063416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 833 0.0027956832200288773</internalNodes>
          <leafValues>0.1016436517238617 -0.34172365069389343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.02137715369462967</internalNodes>
          <leafValues>-0.5716376304626465 0.04124198108911514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.004022596403956413</internalNodes>
          <leafValues>0.37418773770332336 -0.1010049432516098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 -0.010156035423278809</internalNodes>
          <leafValues>0.37913814187049866 -0.08389957994222641</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 698 -0.017575129866600037</internalNodes>
          <leafValues>0.24241021275520325 -0.11609230935573578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 704 0.0060534290969371796</internalNodes>
          <leafValues>-0.07494143396615982 0.37388351559638977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.009397923946380615</internalNodes>
          <leafValues>0.09855057299137115 -0.30078738927841187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 -0.029986374080181122</internalNodes>
          <leafValues>-0.6361895203590393 0.041098784655332565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 -0.012455634772777557</internalNodes>
          <leafValues>0.38438233733177185 -0.07761619240045547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 661 -0.03170144557952881</internalNodes>
          <leafValues>-0.7196596264839172 0.04889346659183502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 809 0.0004922430962324142</internalNodes>
          <leafValues>0.09739317744970322 -0.27980390191078186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.06932775676250458</internalNodes>
          <leafValues>-0.5352306365966797 0.047760721296072006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 742 -0.002038829028606415</internalNodes>
          <leafValues>0.24657438695430756 -0.11867062747478485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.001437520608305931</internalNodes>
          <leafValues>0.06205803528428078 -0.44777488708496094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.039008110761642456</internalNodes>
          <leafValues>-0.1146201640367508 0.24089553952217102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 0.0014113876968622208</internalNodes>
          <leafValues>-0.11315850913524628 0.24011202156543732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.01178910955786705</internalNodes>
          <leafValues>0.22479870915412903 -0.11639710515737534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 673 -0.04219904541969299</internalNodes>
          <leafValues>0.3456306457519531 -0.07571852952241898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 706 0.01908472180366516</internalNodes>
          <leafValues>-0.1519821435213089 0.1869467943906784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 804 -0.0031464360654354095</internalNodes>
          <leafValues>-0.25099459290504456 0.10235052555799484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.042344167828559875</internalNodes>
          <leafValues>0.2533732056617737 -0.1074003055691719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.34113264083862305</internalNodes>
          <leafValues>-0.06071505695581436 0.5169765949249268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 0.0012778304517269135</internalNodes>
          <leafValues>-0.0840158760547638 0.3411254286766052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 0.0019487105309963226</internalNodes>
          <leafValues>-0.13092701137065887 0.24597246944904327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 473 0.0061073340475559235</internalNodes>
          <leafValues>-0.10865648835897446 0.2455345094203949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 716 -0.0050856806337833405</internalNodes>
          <leafValues>0.2996786832809448 -0.0987878367304802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 834 0.008377108722925186</internalNodes>
          <leafValues>0.054451342672109604 -0.46960654854774475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.006225010380148888</internalNodes>
          <leafValues>0.2831364870071411 -0.09385509043931961</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.025813419371843338</internalNodes>
          <leafValues>-0.6915767788887024 0.03583915904164314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 -0.0035832151770591736</internalNodes>
          <leafValues>0.32598090171813965 -0.08223598450422287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 577 0.008342914283275604</internalNodes>
          <leafValues>0.06973075866699219 -0.4240052402019501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.001912582665681839</internalNodes>
          <leafValues>0.18120448291301727 -0.14938831329345703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 802 0.003282736986875534</internalNodes>
          <leafValues>0.08992931991815567 -0.2730633318424225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 0.0023633483797311783</internalNodes>
          <leafValues>-0.08920416235923767 0.2914429306983948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 -0.01353926956653595</internalNodes>
          <leafValues>-0.367499977350235 0.06995269656181335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.0038170889019966125</internalNodes>
          <leafValues>-0.12855690717697144 0.20601886510849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.0008254973217844963</internalNodes>
          <leafValues>0.07307777553796768 -0.3757757544517517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 651 -0.008061384782195091</internalNodes>
          <leafValues>0.4277329742908478 -0.05803043395280838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 600 -0.003456828184425831</internalNodes>
          <leafValues>-0.2950092554092407 0.08829794824123383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.00028718821704387665</internalNodes>
          <leafValues>0.1524275839328766 -0.1671425849199295</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.0324474573135376</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 142 -0.2821783125400543</internalNodes>
          <leafValues>0.810178816318512 -0.0969720184803009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.11591905355453491</internalNodes>
          <leafValues>0.4109784960746765 -0.11022774130105972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.0541628822684288</internalNodes>
          <leafValues>0.40355196595191956 -0.0927991271018982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 -0.00434938445687294</internalNodes>
          <leafValues>0.33379989862442017 -0.1736937314271927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 686 -0.00276924017816782</internalNodes>
          <leafValues>0.45446014404296875 -0.06100840121507645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 856 0.0004141759127378464</internalNodes>
          <leafValues>0.12278499454259872 -0.2848093509674072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 561 0.004747180268168449</internalNodes>
          <leafValues>-0.07812171429395676 0.414502888917923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 468 0.0026003215461969376</internalNodes>
          <leafValues>-0.1618688404560089 0.3266943097114563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 0.0483548641204834</internalNodes>
          <leafValues>0.08594333380460739 -0.4631612002849579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 0.0030021462589502335</internalNodes>
          <leafValues>-0.12267085164785385 0.28000250458717346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.029581785202026367</internalNodes>
          <leafValues>-0.15922902524471283 0.22290512919425964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.1855483055114746</internalNodes>
          <leafValues>-0.8300750255584717 0.05557059124112129</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 645 0.007033221423625946</internalNodes>
          <leafValues>-0.10323265194892883 0.3037469983100891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0019077472388744354</internalNodes>
          <leafValues>-0.2821279764175415 0.10844636708498001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 654 0.03923441469669342</internalNodes>
          <leafValues>-0.15569600462913513 0.19568586349487305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 0.005084089934825897</internalNodes>
          <leafValues>-0.11272898316383362 0.29475632309913635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 576 -0.0036381185054779053</internalNodes>
          <leafValues>0.20555263757705688 -0.13924847543239594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 -0.09005280584096909</internalNodes>
          <leafValues>-0.7019111514091492 0.03004142828285694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 787 0.0004233485087752342</internalNodes>
          <leafValues>0.11176066845655441 -0.28155040740966797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 835 0.01023450493812561</internalNodes>
          <leafValues>0.06829594820737839 -0.3684973120689392</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 596 0.011471018195152283</internalNodes>
          <leafValues>0.038803309202194214 -0.6142733097076416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.006870102137327194</internalNodes>
          <leafValues>-0.48353278636932373 0.04757541045546532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 599 -0.030963942408561707</internalNodes>
          <leafValues>-0.4251477122306824 0.05786614865064621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.0032593533396720886</internalNodes>
          <leafValues>-0.09870994091033936 0.2949022352695465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 -0.013331791386008263</internalNodes>
          <leafValues>-0.6178081035614014 0.03995802626013756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.09486125409603119</internalNodes>
          <leafValues>0.023943131789565086 -0.8709659576416016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 0.05760204792022705</internalNodes>
          <leafValues>0.046531617641448975 -0.43835633993148804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 613 -0.0131206214427948</internalNodes>
          <leafValues>0.467992901802063 -0.049485981464385986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.06417832523584366</internalNodes>
          <leafValues>-0.6194064021110535 0.03695421665906906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 815 0.002082608640193939</internalNodes>
          <leafValues>0.07452822476625443 -0.30415472388267517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.0017418339848518372</internalNodes>
          <leafValues>0.0827486589550972 -0.2527361214160919</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 705 -0.0068311747163534164</internalNodes>
          <leafValues>0.30593469738960266 -0.07555713504552841</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 -0.01104394719004631</internalNodes>
          <leafValues>0.3562610447406769 -0.062431059777736664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 714 0.0003342851996421814</internalNodes>
          <leafValues>-0.13097138702869415 0.18368034064769745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.02887405827641487</internalNodes>
          <leafValues>-0.5066936612129211 0.049243535846471786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.10360342264175415</internalNodes>
          <leafValues>-0.07634274661540985 0.2879098653793335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.031629160046577454</internalNodes>
          <leafValues>0.28352826833724976 -0.09180053323507309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 760 0.013277774676680565</internalNodes>
          <leafValues>0.04073607176542282 -0.6443096995353699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.03913713991641998</internalNodes>
          <leafValues>0.04394931346178055 -0.4593299627304077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.0025521963834762573</internalNodes>
          <leafValues>0.16738633811473846 -0.12594065070152283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.006708143278956413</internalNodes>
          <leafValues>0.04687300696969032 -0.4637284576892853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 534 -0.0039316024631261826</internalNodes>
          <leafValues>0.23254908621311188 -0.09910484403371811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 707 0.0849723219871521</internalNodes>
          <leafValues>-0.07752155512571335 0.2902566194534302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 -0.02808362990617752</internalNodes>
          <leafValues>0.31810420751571655 -0.07193689048290253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 0.022777840495109558</internalNodes>
          <leafValues>-0.09565520286560059 0.23088495433330536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.002676086500287056</internalNodes>
          <leafValues>-0.3899673819541931 0.06465618312358856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 631 0.0023224465548992157</internalNodes>
          <leafValues>-0.09291207045316696 0.24588552117347717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.05483311414718628</internalNodes>
          <leafValues>-0.5522866249084473 0.04449392855167389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 813 0.008897818624973297</internalNodes>
          <leafValues>0.03403722122311592 -0.5575687289237976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 484 -0.11871619522571564</internalNodes>
          <leafValues>-0.591006338596344 0.033859673887491226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 566 -0.03189605474472046</internalNodes>
          <leafValues>0.28086739778518677 -0.08018442988395691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 852 -0.0013340120203793049</internalNodes>
          <leafValues>-0.3967891335487366 0.06031259894371033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 754 -0.028859443962574005</internalNodes>
          <leafValues>0.37517011165618896 -0.06102318689227104</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>59</maxWeakCount>
      <stageThreshold>-1.0330827236175537</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 238 -0.09207826852798462</internalNodes>
          <leafValues>0.5583126544952393 -0.15937940776348114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 634 0.13149255514144897</internalNodes>
          <leafValues>-0.10566210001707077 0.43563663959503174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 0.0062429532408714294</internalNodes>
          <leafValues>-0.11250662803649902 0.3285559415817261</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 -0.009750738739967346</internalNodes>
          <leafValues>0.4603935778141022 -0.13210706412792206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 -0.0014438573271036148</internalNodes>
          <leafValues>0.3277682065963745 -0.10744974762201309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 0.008468955755233765</internalNodes>
          <leafValues>0.06532834470272064 -0.4508384168148041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 557 0.006196767091751099</internalNodes>
          <leafValues>-0.10096912086009979 0.28285372257232666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 680 -0.001888718456029892</internalNodes>
          <leafValues>0.3971831500530243 -0.07333605736494064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 -0.01895403116941452</internalNodes>
          <leafValues>0.2838742136955261 -0.0978832095861435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 0.0007027257233858109</internalNodes>
          <leafValues>-0.17563559114933014 0.23553436994552612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 823 0.00490749254822731</internalNodes>
          <leafValues>0.09600337594747543 -0.3207186162471771</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.004070242866873741</internalNodes>
          <leafValues>-0.32523223757743835 0.08105550706386566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 0.006512776017189026</internalNodes>
          <leafValues>0.0780058205127716 -0.35238248109817505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.25231948494911194</internalNodes>
          <leafValues>-0.4632452428340912 0.05647054314613342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 691 -0.002809644676744938</internalNodes>
          <leafValues>0.4221973121166229 -0.06586749106645584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.0029275398701429367</internalNodes>
          <leafValues>0.08570633083581924 -0.3227194547653198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 -0.24282310903072357</internalNodes>
          <leafValues>-0.7315711975097656 0.026265021413564682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 818 0.0022684140130877495</internalNodes>
          <leafValues>0.06393275409936905 -0.38799813389778137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 -0.0005476293154060841</internalNodes>
          <leafValues>0.21855421364307404 -0.10786165297031403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 640 -0.11160676181316376</internalNodes>
          <leafValues>0.27927663922309875 -0.08681637048721313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 649 0.00860626995563507</internalNodes>
          <leafValues>-0.14883969724178314 0.15597617626190186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.23224756121635437</internalNodes>
          <leafValues>-0.6710094809532166 0.03582042083144188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 814 0.007420234382152557</internalNodes>
          <leafValues>0.08823636919260025 -0.2678091824054718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 669 -0.034700796008110046</internalNodes>
          <leafValues>-0.607732355594635 0.03879201039671898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.07604662328958511</internalNodes>
          <leafValues>-0.5224020481109619 0.041148994117975235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 585 -0.005192413926124573</internalNodes>
          <leafValues>0.2482418566942215 -0.08492937684059143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 0.0014934055507183075</internalNodes>
          <leafValues>-0.09127689152956009 0.233921617269516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 497 0.004040321335196495</internalNodes>
          <leafValues>0.05449545755982399 -0.436644583940506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 0.001527717337012291</internalNodes>
          <leafValues>-0.06705250591039658 0.3573666512966156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.019255444407463074</internalNodes>
          <leafValues>0.05165451392531395 -0.4875144958496094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.07779073715209961</internalNodes>
          <leafValues>0.40515169501304626 -0.05737123638391495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.022209525108337402</internalNodes>
          <leafValues>0.04497189074754715 -0.543913722038269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 0.002042960375547409</internalNodes>
          <leafValues>-0.09582354128360748 0.22074569761753082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 0.004208765923976898</internalNodes>
          <leafValues>-0.07988477498292923 0.27365943789482117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 722 -0.061781540513038635</internalNodes>
          <leafValues>0.4378800094127655 -0.04992051050066948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 -0.003601104486733675</internalNodes>
          <leafValues>-0.6488297581672668 0.03687376528978348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 819 -0.0017899270169436932</internalNodes>
          <leafValues>-0.4121098220348358 0.04752323031425476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 801 0.008140988647937775</internalNodes>
          <leafValues>0.07251733541488647 -0.2932320237159729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 0.0012351218611001968</internalNodes>
          <leafValues>-0.10969354957342148 0.18693850934505463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 810 -0.00582453329116106</internalNodes>
          <leafValues>-0.5915698409080505 0.0381828136742115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 748 0.00035070162266492844</internalNodes>
          <leafValues>-0.11526650935411453 0.20704719424247742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 0.005845710635185242</internalNodes>
          <leafValues>-0.069309763610363 0.26166918873786926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 849 0.005357455462217331</internalNodes>
          <leafValues>0.061135414987802505 -0.35414543747901917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 528 0.021879278123378754</internalNodes>
          <leafValues>0.03207043185830116 -0.6217847466468811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.06786656379699707</internalNodes>
          <leafValues>-0.09968306124210358 0.23560072481632233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.026884103193879128</internalNodes>
          <leafValues>-0.5274839401245117 0.03737815096974373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 770 -0.0009594382718205452</internalNodes>
          <leafValues>0.27982842922210693 -0.09364575892686844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.02164483815431595</internalNodes>
          <leafValues>0.2568424344062805 -0.08015937358140945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 553 0.03626143932342529</internalNodes>
          <leafValues>-0.11311978846788406 0.18734176456928253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 563 0.0032040197402238846</internalNodes>
          <leafValues>-0.09647494554519653 0.2732963263988495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.060675233602523804</internalNodes>
          <leafValues>-0.547822892665863 0.047730036079883575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 737 -0.0006751064211130142</internalNodes>
          <leafValues>0.2137700617313385 -0.10355795919895172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 670 0.04258619248867035</internalNodes>
          <leafValues>0.04107050225138664 -0.647594690322876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 703 -0.0007778368890285492</internalNodes>
          <leafValues>0.22479765117168427 -0.10865027457475662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0005279872566461563</internalNodes>
          <leafValues>0.09870948642492294 -0.24326889216899872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.0010269125923514366</internalNodes>
          <leafValues>0.08393184095621109 -0.2459968626499176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 715 0.00943692959845066</internalNodes>
          <leafValues>-0.03886375203728676 0.5874645113945007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.0012910347431898117</internalNodes>
          <leafValues>0.07499732077121735 -0.2774234712123871</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 0.002880629152059555</internalNodes>
          <leafValues>-0.10416821390390396 0.19596388936042786</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>58</maxWeakCount>
      <stageThreshold>-0.9476770758628845</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 144 -0.05560119450092316</internalNodes>
          <leafValues>0.7496962547302246 -0.11181854456663132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 507 0.015219032764434814</internalNodes>
          <leafValues>-0.1548478603363037 0.2922106683254242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.09295257925987244</internalNodes>
          <leafValues>0.2591020464897156 -0.1465778797864914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 0.23204785585403442</internalNodes>
          <leafValues>0.017231766134500504 -0.7013233304023743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 769 -0.00988883525133133</internalNodes>
          <leafValues>0.2402394711971283 -0.13727813959121704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 617 0.00925750657916069</internalNodes>
          <leafValues>-0.048914726823568344 0.5413510799407959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 -0.0008885208517313004</internalNodes>
          <leafValues>0.2445409893989563 -0.13725419342517853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.0021849963814020157</internalNodes>
          <leafValues>0.2179202437400818 -0.12043793499469757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 0.0008702315390110016</internalNodes>
          <leafValues>-0.10380721837282181 0.27218523621559143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 838 -0.00299176387488842</internalNodes>
          <leafValues>-0.29921451210975647 0.08211654424667358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 594 -0.010636871680617332</internalNodes>
          <leafValues>0.4792245328426361 -0.04464871063828468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 800 -0.0048500047996640205</internalNodes>
          <leafValues>-0.4355800449848175 0.056848350912332535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 -0.06454627960920334</internalNodes>
          <leafValues>-0.658943772315979 0.03435475379228592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 -0.007009007036685944</internalNodes>
          <leafValues>0.3350522816181183 -0.07817350327968597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.0032676607370376587</internalNodes>
          <leafValues>-0.09926337003707886 0.24949273467063904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.058133564889431</internalNodes>
          <leafValues>0.05824631452560425 -0.4098530411720276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.11495949327945709</internalNodes>
          <leafValues>0.03789062425494194 -0.5770778059959412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 740 -0.05967722833156586</internalNodes>
          <leafValues>-0.6101174354553223 0.032697759568691254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.0631207674741745</internalNodes>
          <leafValues>-0.4707522988319397 0.041388753801584244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 0.02375049516558647</internalNodes>
          <leafValues>0.02875600941479206 -0.6243273615837097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 -0.10752233862876892</internalNodes>
          <leafValues>-0.6240261793136597 0.03166227042675018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 741 -0.008859366178512573</internalNodes>
          <leafValues>0.43235015869140625 -0.05104320868849754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 -0.017066309228539467</internalNodes>
          <leafValues>-0.57530277967453 0.04680629074573517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 0.003755621612071991</internalNodes>
          <leafValues>0.09372936934232712 -0.22266767919063568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 713 0.0034118928015232086</internalNodes>
          <leafValues>-0.08218957483768463 0.27418699860572815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.004277821630239487</internalNodes>
          <leafValues>-0.24906772375106812 0.08257157355546951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.016172394156455994</internalNodes>
          <leafValues>-0.09359022974967957 0.22114403545856476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 633 0.004061505198478699</internalNodes>
          <leafValues>-0.11361733078956604 0.19798493385314941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.5003408193588257</internalNodes>
          <leafValues>0.7678582668304443 -0.02319021336734295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.014092609286308289</internalNodes>
          <leafValues>-0.1472586691379547 0.14729249477386475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.04672849178314209</internalNodes>
          <leafValues>-0.617785632610321 0.03351211175322533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 0.010987445712089539</internalNodes>
          <leafValues>-0.07784594595432281 0.2707555294036865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.007170055061578751</internalNodes>
          <leafValues>0.3934342563152313 -0.06135737895965576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.002937115728855133</internalNodes>
          <leafValues>0.08480754494667053 -0.24318163096904755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 -0.027202919125556946</internalNodes>
          <leafValues>0.24008406698703766 -0.08069540560245514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 662 -0.02031153440475464</internalNodes>
          <leafValues>-0.3290152847766876 0.07935110479593277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 717 0.0011693965643644333</internalNodes>
          <leafValues>-0.09558527171611786 0.21874752640724182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.012794643640518188</internalNodes>
          <leafValues>-0.07651186734437943 0.26857244968414307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 0.03788729012012482</internalNodes>
          <leafValues>0.06600011140108109 -0.29548409581184387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 529 -0.007442222908139229</internalNodes>
          <leafValues>0.3245728611946106 -0.06629263609647751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 625 0.0024438444525003433</internalNodes>
          <leafValues>-0.07120675593614578 0.26857462525367737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 790 0.00036210380494594574</internalNodes>
          <leafValues>0.10118619352579117 -0.21396733820438385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 845 0.003681323491036892</internalNodes>
          <leafValues>0.021498266607522964 -0.8574594855308533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 728 -0.02663804590702057</internalNodes>
          <leafValues>0.23018857836723328 -0.08995188772678375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 512 -0.08608901500701904</internalNodes>
          <leafValues>-0.5815030336380005 0.039508458226919174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 -0.025126084685325623</internalNodes>
          <leafValues>-0.35856136679649353 0.056230273097753525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 667 0.0013588005676865578</internalNodes>
          <leafValues>-0.06453385949134827 0.30217427015304565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.0563652366399765</internalNodes>
          <leafValues>0.047681115567684174 -0.46629753708839417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 0.008471660315990448</internalNodes>
          <leafValues>-0.08552293479442596 0.22661852836608887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 851 -0.0036308150738477707</internalNodes>
          <leafValues>-0.5248770117759705 0.03722083941102028</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 541 -0.0005277674645185471</internalNodes>
          <leafValues>0.1679263412952423 -0.11525151133537292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 564 0.01852068305015564</internalNodes>
          <leafValues>0.03564867749810219 -0.756513774394989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.004752825945615768</internalNodes>
          <leafValues>0.05272494629025459 -0.31843459606170654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 0.0014191186055541039</internalNodes>
          <leafValues>-0.055160216987133026 0.3261457085609436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 755 0.003699793480336666</internalNodes>
          <leafValues>-0.049033958464860916 0.3698406219482422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0045581962913274765</internalNodes>
          <leafValues>-0.37435051798820496 0.050915446132421494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.02376304566860199</internalNodes>
          <leafValues>-0.09929077327251434 0.21400661766529083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 750 -0.0037705376744270325</internalNodes>
          <leafValues>0.15770870447158813 -0.12826921045780182</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-0.9544432759284973</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 94 -0.25367555022239685</internalNodes>
          <leafValues>0.58475261926651 -0.1830718070268631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 580 -0.063700370490551</internalNodes>
          <leafValues>0.41211244463920593 -0.11748621612787247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.6371199488639832</internalNodes>
          <leafValues>0.7491922378540039 -0.043827950954437256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.33717456459999084</internalNodes>
          <leafValues>-0.8537655472755432 0.026936864480376244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.005241192877292633</internalNodes>
          <leafValues>-0.07893336564302444 0.33260971307754517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 0.0852508693933487</internalNodes>
          <leafValues>0.04387449845671654 -0.5398380756378174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 701 -0.001163361594080925</internalNodes>
          <leafValues>0.2624393403530121 -0.10173532366752625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 606 0.0020266249775886536</internalNodes>
          <leafValues>-0.13628073036670685 0.1997372806072235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 678 -0.002572484314441681</internalNodes>
          <leafValues>0.23777960240840912 -0.09865070879459381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 791 0.024990428239107132</internalNodes>
          <leafValues>0.0373922660946846 -0.6035646796226501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.00305880606174469</internalNodes>
          <leafValues>-0.28969770669937134 0.07239127159118652</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 546 0.0044517070055007935</internalNodes>
          <leafValues>-0.1056966632604599 0.20169828832149506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 556 -0.006403863430023193</internalNodes>
          <leafValues>0.28046882152557373 -0.09926234930753708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 0.04392920434474945</internalNodes>
          <leafValues>0.038040585815906525 -0.7088024616241455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 0.008558414876461029</internalNodes>
          <leafValues>0.025956932455301285 -0.7076296806335449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.006062814965844154</internalNodes>
          <leafValues>-0.4116581380367279 0.040377672761678696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.5319204330444336</internalNodes>
          <leafValues>-0.7552460432052612 0.026728985831141472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 850 -0.005385941825807095</internalNodes>
          <leafValues>-0.6859684586524963 0.02614641934633255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 647 -0.001839861273765564</internalNodes>
          <leafValues>0.08845038712024689 -0.2359195500612259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 624 0.007167074829339981</internalNodes>
          <leafValues>-0.07082534581422806 0.34655851125717163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.007568039000034332</internalNodes>
          <leafValues>-0.08162873238325119 0.30818167328834534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.006919100880622864</internalNodes>
          <leafValues>-0.09400605410337448 0.19594800472259521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 -0.012151658535003662</internalNodes>
          <leafValues>0.19606055319309235 -0.10624146461486816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.05499899387359619</internalNodes>
          <leafValues>-0.10359582304954529 0.237799271941185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 0.028816431760787964</internalNodes>
          <leafValues>0.05983257666230202 -0.35058891773223877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.0018575210124254227</internalNodes>
          <leafValues>0.05529838055372238 -0.30395957827568054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.1357312798500061</internalNodes>
          <leafValues>-0.5370053052902222 0.03150464966893196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 718 -0.0501297265291214</internalNodes>
          <leafValues>-0.6990114450454712 0.023557035252451897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 779 0.0011488506570458412</internalNodes>
          <leafValues>-0.06583338975906372 0.29413437843322754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 826 0.001509038731455803</internalNodes>
          <leafValues>0.07942035049200058 -0.28540661931037903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.006313130259513855</internalNodes>
          <leafValues>-0.153941810131073 0.12223800271749496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.002691127359867096</internalNodes>
          <leafValues>0.07230918109416962 -0.26615941524505615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.0037717819213867188</internalNodes>
          <leafValues>0.2563815414905548 -0.09257557988166809</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.0024830326437950134</internalNodes>
          <leafValues>-0.11847668886184692 0.1856631338596344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 720 0.0640525072813034</internalNodes>
          <leafValues>-0.03389764577150345 0.4753999710083008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 0.010014697909355164</internalNodes>
          <leafValues>-0.06815395504236221 0.26500850915908813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 0.014106899499893188</internalNodes>
          <leafValues>0.04368608817458153 -0.4438134431838989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.0006477171555161476</internalNodes>
          <leafValues>0.20268875360488892 -0.10716144740581512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.0008046794682741165</internalNodes>
          <leafValues>-0.2148728370666504 0.0802437961101532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 0.056498996913433075</internalNodes>
          <leafValues>0.024645935744047165 -0.7254208326339722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.01389351487159729</internalNodes>
          <leafValues>0.17132194340229034 -0.10895951837301254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.12323430180549622</internalNodes>
          <leafValues>-0.686403751373291 0.033192720264196396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0019717514514923096</internalNodes>
          <leafValues>0.16682805120944977 -0.11421086639165878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 842 -0.005092882085591555</internalNodes>
          <leafValues>-0.5860548615455627 0.0338311605155468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 615 0.001705242320895195</internalNodes>
          <leafValues>-0.07940968126058578 0.24534989893436432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 618 -0.002937350422143936</internalNodes>
          <leafValues>0.23279398679733276 -0.12067242711782455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.14088371396064758</internalNodes>
          <leafValues>-0.769877016544342 0.028439754620194435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 846 0.0013129394501447678</internalNodes>
          <leafValues>0.06544473767280579 -0.26253411173820496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.013808246701955795</internalNodes>
          <leafValues>-0.3217519223690033 0.051475413143634796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 774 -0.01560617983341217</internalNodes>
          <leafValues>0.2053796797990799 -0.08469465374946594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 0.02210134267807007</internalNodes>
          <leafValues>-0.13465958833694458 0.13625551760196686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 747 0.0006278529763221741</internalNodes>
          <leafValues>-0.1233958825469017 0.16310222446918488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.30445846915245056</internalNodes>
          <leafValues>0.9458655714988708 -0.017199235036969185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 -0.046272993087768555</internalNodes>
          <leafValues>-0.4252251088619232 0.05045873299241066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.009378034621477127</internalNodes>
          <leafValues>0.23964068293571472 -0.08389006555080414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 0.006547700613737106</internalNodes>
          <leafValues>-0.07741140574216843 0.2175053507089615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 506 0.11072832345962524</internalNodes>
          <leafValues>0.02525622770190239 -0.7357810139656067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.006909172981977463</internalNodes>
          <leafValues>0.036860495805740356 -0.4096929430961609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 477 0.002686595544219017</internalNodes>
          <leafValues>-0.07228732854127884 0.25070321559906006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 -0.0041113924235105515</internalNodes>
          <leafValues>0.21139134466648102 -0.08206085115671158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.008808024227619171</internalNodes>
          <leafValues>0.039570871740579605 -0.5054430365562439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.07471276819705963</internalNodes>
          <leafValues>-0.05832488462328911 0.35970214009284973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 508 -0.01286439597606659</internalNodes>
          <leafValues>0.13067780435085297 -0.2016337513923645</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-0.8501479625701904</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 637 0.14073169231414795</internalNodes>
          <leafValues>-0.23512420058250427 0.4629283547401428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.3619522452354431</internalNodes>
          <leafValues>0.5346388816833496 -0.10251710563898087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 571 -0.07588624209165573</internalNodes>
          <leafValues>0.3315068781375885 -0.10613230615854263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 -0.0022688768804073334</internalNodes>
          <leafValues>0.21648158133029938 -0.1908988505601883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 607 -0.003190489485859871</internalNodes>
          <leafValues>0.5589229464530945 -0.07211581617593765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.17581409215927124</internalNodes>
          <leafValues>-0.6242236495018005 0.04755861684679985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 752 0.0053617507219314575</internalNodes>
          <leafValues>0.07433559745550156 -0.353167325258255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.3642179071903229</internalNodes>
          <leafValues>-0.44783809781074524 0.06992954015731812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.002988941967487335</internalNodes>
          <leafValues>0.13047479093074799 -0.1861007958650589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 766 0.0012352894991636276</internalNodes>
          <leafValues>-0.0975654199719429 0.28100547194480896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 746 0.004612661898136139</internalNodes>
          <leafValues>-0.05857926234602928 0.3961092531681061</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 841 0.008423566818237305</internalNodes>
          <leafValues>0.06597580015659332 -0.45433929562568665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 784 0.009147889912128448</internalNodes>
          <leafValues>0.03532685711979866 -0.6030312180519104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 559 0.15174466371536255</internalNodes>
          <leafValues>0.03278079256415367 -0.7560434937477112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 785 0.006176356226205826</internalNodes>
          <leafValues>0.07331912964582443 -0.34221816062927246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 -0.0008573560044169426</internalNodes>
          <leafValues>0.21947050094604492 -0.1109517440199852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 0.004604600369930267</internalNodes>
          <leafValues>-0.11187955737113953 0.227529838681221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 -0.009019192308187485</internalNodes>
          <leafValues>0.34573328495025635 -0.08395472913980484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.10091511905193329</internalNodes>
          <leafValues>0.03175264969468117 -0.6980910897254944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 805 -0.0005248533561825752</internalNodes>
          <leafValues>-0.23696553707122803 0.10300305485725403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 -0.06973327696323395</internalNodes>
          <leafValues>-0.8144898414611816 0.025956377387046814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 524 0.05311618745326996</internalNodes>
          <leafValues>0.039732713252305984 -0.5319880247116089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.023457825183868408</internalNodes>
          <leafValues>0.32255125045776367 -0.08521094918251038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.0023221196606755257</internalNodes>
          <leafValues>-0.41189098358154297 0.058581024408340454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 639 -0.0017754584550857544</internalNodes>
          <leafValues>0.20210795104503632 -0.11486665159463882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 537 -0.002181047573685646</internalNodes>
          <leafValues>0.23578761518001556 -0.09094727039337158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 604 -0.01758946105837822</internalNodes>
          <leafValues>-0.34045401215553284 0.07506226748228073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 -0.040074482560157776</internalNodes>
          <leafValues>0.24290716648101807 -0.08988648653030396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 586 0.003277762793004513</internalNodes>
          <leafValues>0.04742828756570816 -0.46384960412979126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 627 0.004512101411819458</internalNodes>
          <leafValues>-0.08160554617643356 0.29559436440467834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 719 0.12064743041992188</internalNodes>
          <leafValues>0.025837574154138565 -0.8447436094284058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 0.0009094113484025002</internalNodes>
          <leafValues>-0.08146575093269348 0.2417360097169876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.0020430972799658775</internalNodes>
          <leafValues>-0.31282302737236023 0.0703698992729187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.0013889260590076447</internalNodes>
          <leafValues>0.1397971510887146 -0.1435983031988144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.007968634366989136</internalNodes>
          <leafValues>-0.22969220578670502 0.09985583275556564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.02777658961713314</internalNodes>
          <leafValues>-0.5942690372467041 0.03234066814184189</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.0030268020927906036</internalNodes>
          <leafValues>-0.10831788182258606 0.20792321860790253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.002181258052587509</internalNodes>
          <leafValues>0.22352264821529388 -0.0929419994354248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 -0.03441993519663811</internalNodes>
          <leafValues>-0.8985001444816589 0.021161166951060295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 623 -0.023420095443725586</internalNodes>
          <leafValues>0.18821664154529572 -0.10128132253885269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 474 0.01396750658750534</internalNodes>
          <leafValues>0.04680732637643814 -0.4908096194267273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 -0.034769412130117416</internalNodes>
          <leafValues>-0.510226845741272 0.032589156180620193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 621 0.008060615509748459</internalNodes>
          <leafValues>0.05425286665558815 -0.3600371778011322</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.11066319048404694</internalNodes>
          <leafValues>0.8043318390846252 -0.02573101781308651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 829 -0.0038082078099250793</internalNodes>
          <leafValues>-0.1983383595943451 0.10652918368577957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 -0.0043653398752212524</internalNodes>
          <leafValues>0.25560638308525085 -0.078600212931633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.06811320781707764</internalNodes>
          <leafValues>0.2287166863679886 -0.10038131475448608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.009535439312458038</internalNodes>
          <leafValues>0.3399527072906494 -0.054775554686784744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.005056444555521011</internalNodes>
          <leafValues>-0.19486397504806519 0.10688324272632599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 657 0.006823532283306122</internalNodes>
          <leafValues>-0.10840839892625809 0.17981849610805511</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 0.05184567719697952</internalNodes>
          <leafValues>0.056305449455976486 -0.3990227282047272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.07786445319652557</internalNodes>
          <leafValues>-0.07665591686964035 0.24903583526611328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 572 0.0061623211950063705</internalNodes>
          <leafValues>-0.06883825361728668 0.2831624448299408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 591 0.011668026447296143</internalNodes>
          <leafValues>0.035710565745830536 -0.5301834344863892</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>68</maxWeakCount>
      <stageThreshold>-0.9402191042900085</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 230 -0.20928242802619934</internalNodes>
          <leafValues>0.522580623626709 -0.14885495603084564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 -0.014412833377718925</internalNodes>
          <leafValues>0.4761233925819397 -0.11067967116832733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.008677709847688675</internalNodes>
          <leafValues>-0.0715533047914505 0.4589618444442749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 855 0.0035068392753601074</internalNodes>
          <leafValues>0.07264570146799088 -0.28431472182273865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 730 0.001644754782319069</internalNodes>
          <leafValues>-0.16128714382648468 0.18888215720653534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.004611015319824219</internalNodes>
          <leafValues>-0.07991024851799011 0.2553112506866455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.019972223788499832</internalNodes>
          <leafValues>0.3920050859451294 -0.08101916313171387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.04119688272476196</internalNodes>
          <leafValues>-0.4826820492744446 0.05800718814134598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 588 -0.002364814281463623</internalNodes>
          <leafValues>0.21268320083618164 -0.10309502482414246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.00047656241804361343</internalNodes>
          <leafValues>-0.2412198930978775 0.10728821158409119</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.03576400876045227</internalNodes>
          <leafValues>-0.078995481133461 0.3188577890396118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 854 -0.004559975117444992</internalNodes>
          <leafValues>-0.24481302499771118 0.09278329461812973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 0.001686934381723404</internalNodes>
          <leafValues>0.08496937900781631 -0.25918465852737427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.2199990451335907</internalNodes>
          <leafValues>-0.7727881669998169 0.030861347913742065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 -0.014258816838264465</internalNodes>
          <leafValues>0.20257793366909027 -0.10205024480819702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 565 0.008961336687207222</internalNodes>
          <leafValues>0.04238809645175934 -0.7514959573745728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.009953727014362812</internalNodes>
          <leafValues>-0.5216622948646545 0.0415390282869339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 839 -0.0005457079969346523</internalNodes>
          <leafValues>-0.28045764565467834 0.0670962929725647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 0.0025469791144132614</internalNodes>
          <leafValues>-0.07896918058395386 0.24436607956886292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.002662030979990959</internalNodes>
          <leafValues>0.14128337800502777 -0.15208368003368378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 711 0.010404758155345917</internalNodes>
          <leafValues>-0.08525097370147705 0.2406577318906784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.11221501231193542</internalNodes>
          <leafValues>0.025416472926735878 -0.7668792605400085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 857 -0.002200793009251356</internalNodes>
          <leafValues>-0.5163503289222717 0.0379178486764431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.010888330638408661</internalNodes>
          <leafValues>-0.09851250797510147 0.20871733129024506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 680 0.00244155153632164</internalNodes>
          <leafValues>-0.05821484327316284 0.3159501254558563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.14736783504486084</internalNodes>
          <leafValues>-0.6392866969108582 0.025408903136849403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.008208846673369408</internalNodes>
          <leafValues>-0.721210777759552 0.024318711832165718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 0.002940002828836441</internalNodes>
          <leafValues>-0.09431914240121841 0.22133095562458038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 0.005326412618160248</internalNodes>
          <leafValues>-0.08018555492162704 0.22951671481132507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.0016460418701171875</internalNodes>
          <leafValues>0.06953083723783493 -0.29374265670776367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.005667064338922501</internalNodes>
          <leafValues>-0.08328827470541 0.2283303588628769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 630 0.0019884053617715836</internalNodes>
          <leafValues>-0.08312361687421799 0.2590588629245758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 531 0.013709358870983124</internalNodes>
          <leafValues>0.04647933691740036 -0.4848789870738983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 0.003143422305583954</internalNodes>
          <leafValues>-0.1009967029094696 0.20360484719276428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 -0.0068291714414954185</internalNodes>
          <leafValues>-0.5676189661026001 0.03528976812958717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 483 0.006826955825090408</internalNodes>
          <leafValues>-0.08031662553548813 0.24765969812870026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 702 0.006697181612253189</internalNodes>
          <leafValues>0.05001484230160713 -0.36676445603370667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.06518378108739853</internalNodes>
          <leafValues>-0.5081173777580261 0.033971693366765976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.04172369837760925</internalNodes>
          <leafValues>-0.08488111197948456 0.22209611535072327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 579 -0.04152083396911621</internalNodes>
          <leafValues>0.17555128037929535 -0.142603799700737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.03391760587692261</internalNodes>
          <leafValues>0.16561798751354218 -0.1146259680390358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 772 -0.0009851288050413132</internalNodes>
          <leafValues>-0.22203558683395386 0.08724475651979446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 0.003878392279148102</internalNodes>
          <leafValues>-0.09600262343883514 0.20400342345237732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.11054784059524536</internalNodes>
          <leafValues>-0.5646035075187683 0.036766137927770615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.0033191898837685585</internalNodes>
          <leafValues>-0.43375763297080994 0.03657620772719383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 689 -0.011340787634253502</internalNodes>
          <leafValues>0.5287524461746216 -0.037355706095695496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.3133523464202881</internalNodes>
          <leafValues>-0.4279019236564636 0.04012982174754143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0075532011687755585</internalNodes>
          <leafValues>-0.4195145070552826 0.03994383662939072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 827 0.005242899060249329</internalNodes>
          <leafValues>0.0228248443454504 -0.6496524214744568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 628 -0.001773148775100708</internalNodes>
          <leafValues>0.2748708426952362 -0.06999465823173523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.11770601570606232</internalNodes>
          <leafValues>0.4682807922363281 -0.033962856978178024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.00013012997806072235</internalNodes>
          <leafValues>-0.14627252519130707 0.1276887059211731</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 -0.008375020697712898</internalNodes>
          <leafValues>0.20361416041851044 -0.08561401069164276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.010390669107437134</internalNodes>
          <leafValues>-0.09812808036804199 0.21233098208904266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 -0.014815643429756165</internalNodes>
          <leafValues>0.1603701412677765 -0.14852768182754517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 0.10361608862876892</internalNodes>
          <leafValues>-0.07875183969736099 0.2354000210762024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 0.07628266513347626</internalNodes>
          <leafValues>0.04873153939843178 -0.4254705607891083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 635 -0.008092807605862617</internalNodes>
          <leafValues>0.29360830783843994 -0.060490790754556656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.0006389953196048737</internalNodes>
          <leafValues>0.08166304975748062 -0.20221509039402008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 583 -0.0052951630204916</internalNodes>
          <leafValues>0.29062142968177795 -0.0645567774772644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 543 0.004293099045753479</internalNodes>
          <leafValues>-0.12326020747423172 0.16940131783485413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.013842776417732239</internalNodes>
          <leafValues>-0.2512763738632202 0.06738492846488953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 -0.02648019790649414</internalNodes>
          <leafValues>0.18831251561641693 -0.09427592158317566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.009466201066970825</internalNodes>
          <leafValues>-0.1333846002817154 0.157539501786232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.05633091926574707</internalNodes>
          <leafValues>0.06317739933729172 -0.2761565148830414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 494 0.009428566321730614</internalNodes>
          <leafValues>0.02013542316854 -0.8057950139045715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 830 0.0006709545850753784</internalNodes>
          <leafValues>0.09495829045772552 -0.18563242256641388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.00042193103581666946</internalNodes>
          <leafValues>0.16296690702438354 -0.1087193638086319</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-0.8700674772262573</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 455 -0.11228233575820923</internalNodes>
          <leafValues>0.5084986090660095 -0.1985446959733963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.6340614557266235</internalNodes>
          <leafValues>0.5507999062538147 -0.09782775491476059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 797 0.002557625062763691</internalNodes>
          <leafValues>0.06945609301328659 -0.5574179887771606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.3552248477935791</internalNodes>
          <leafValues>-0.7501035332679749 0.038537200540304184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 794 -0.001031452789902687</internalNodes>
          <leafValues>-0.27996379137039185 0.08921507745981216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 -0.005147578194737434</internalNodes>
          <leafValues>0.31004756689071655 -0.08260542154312134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.027321849018335342</internalNodes>
          <leafValues>0.32060566544532776 -0.10620848089456558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 0.011024143546819687</internalNodes>
          <leafValues>-0.07248203456401825 0.42105633020401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.017701953649520874</internalNodes>
          <leafValues>-0.10724931210279465 0.223281130194664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.023328181356191635</internalNodes>
          <leafValues>0.03294314444065094 -0.6663733720779419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.002887815237045288</internalNodes>
          <leafValues>0.04892614483833313 -0.4021572172641754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.0032496377825737</internalNodes>
          <leafValues>0.0508616641163826 -0.4169980585575104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 605 0.0029064565896987915</internalNodes>
          <leafValues>-0.09540214389562607 0.23379987478256226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 0.009111322462558746</internalNodes>
          <leafValues>-0.0839138999581337 0.24770033359527588</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 807 -0.0018956754356622696</internalNodes>
          <leafValues>-0.2445720136165619 0.09266044944524765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 -0.027136560529470444</internalNodes>
          <leafValues>0.5342106223106384 -0.04356667771935463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.0029223766177892685</internalNodes>
          <leafValues>0.07811427116394043 -0.262988418340683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 694 -0.00187600776553154</internalNodes>
          <leafValues>0.21171940863132477 -0.09888923168182373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 843 -0.0030442560091614723</internalNodes>
          <leafValues>-0.4050785005092621 0.049360278993844986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.0118340402841568</internalNodes>
          <leafValues>0.05357775464653969 -0.33816659450531006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.13962243497371674</internalNodes>
          <leafValues>-0.7352708578109741 0.02718096412718296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.05147024989128113</internalNodes>
          <leafValues>-0.07938980311155319 0.24498124420642853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 0.037236541509628296</internalNodes>
          <leafValues>0.06036939099431038 -0.31750744581222534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 0.023343726992607117</internalNodes>
          <leafValues>-0.09580535441637039 0.19279560446739197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 0.0007949545979499817</internalNodes>
          <leafValues>-0.08911305665969849 0.2558400630950928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.04275426268577576</internalNodes>
          <leafValues>0.18700729310512543 -0.11577542126178741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.05005417764186859</internalNodes>
          <leafValues>0.2999364733695984 -0.05933145806193352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 -0.0005571227520704269</internalNodes>
          <leafValues>0.18622642755508423 -0.10773009061813354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 812 0.002947228029370308</internalNodes>
          <leafValues>0.024263134226202965 -0.6992547512054443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.00673617422580719</internalNodes>
          <leafValues>0.07354026287794113 -0.27421584725379944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 745 -0.0019778814166784286</internalNodes>
          <leafValues>0.1725737452507019 -0.11264447122812271</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 602 -0.002674371935427189</internalNodes>
          <leafValues>0.29490089416503906 -0.06847316771745682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.0007014116272330284</internalNodes>
          <leafValues>-0.2452709674835205 0.0780249834060669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 -0.0113168740645051</internalNodes>
          <leafValues>-0.859731137752533 0.02233419567346573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 -0.05936271324753761</internalNodes>
          <leafValues>-0.7409986257553101 0.02158251963555813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 0.003419797867536545</internalNodes>
          <leafValues>-0.09105649590492249 0.20963899791240692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.02262202650308609</internalNodes>
          <leafValues>0.05771714821457863 -0.34797894954681396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 0.005568385124206543</internalNodes>
          <leafValues>-0.09574206173419952 0.19060146808624268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 472 -0.007435653358697891</internalNodes>
          <leafValues>0.22829902172088623 -0.10248707234859467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.0033267373219132423</internalNodes>
          <leafValues>-0.35722285509109497 0.054253797978162766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.0440710112452507</internalNodes>
          <leafValues>-0.5476136803627014 0.032827649265527725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.0037588775157928467</internalNodes>
          <leafValues>0.13787586987018585 -0.14595046639442444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 0.028712838888168335</internalNodes>
          <leafValues>-0.033237356692552567 0.55991530418396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.11584299802780151</internalNodes>
          <leafValues>-0.04603587090969086 0.3506305515766144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.0021037179976701736</internalNodes>
          <leafValues>0.05338449403643608 -0.3422968089580536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.009679943323135376</internalNodes>
          <leafValues>0.1681990623474121 -0.11054347455501556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.003838367760181427</internalNodes>
          <leafValues>0.225071981549263 -0.08015431463718414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 0.0009609051048755646</internalNodes>
          <leafValues>-0.0972762405872345 0.23120366036891937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 831 0.0005765603855252266</internalNodes>
          <leafValues>0.09509486705064774 -0.2218874990940094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.023234054446220398</internalNodes>
          <leafValues>-0.6297522783279419 0.029196681454777718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.0037036044523119926</internalNodes>
          <leafValues>-0.8656497597694397 0.015049504116177559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 0.0050425902009010315</internalNodes>
          <leafValues>-0.07716783136129379 0.22396431863307953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.0007801465690135956</internalNodes>
          <leafValues>-0.10956209152936935 0.16588306427001953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.0027206577360630035</internalNodes>
          <leafValues>-0.2821445167064667 0.07022914290428162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.018358640372753143</internalNodes>
          <leafValues>-0.7005530595779419 0.022645916789770126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.001726703718304634</internalNodes>
          <leafValues>0.1930750459432602 -0.10160929709672928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 -0.0009211497381329536</internalNodes>
          <leafValues>0.20162616670131683 -0.08460774272680283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 756 0.013242155313491821</internalNodes>
          <leafValues>-0.04877426102757454 0.35166049003601074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.0059204911813139915</internalNodes>
          <leafValues>-0.8421772718429565 0.01762058213353157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 822 -0.005194302648305893</internalNodes>
          <leafValues>-0.3884902000427246 0.042680539190769196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.012158382683992386</internalNodes>
          <leafValues>0.2643798589706421 -0.06737559288740158</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>73</maxWeakCount>
      <stageThreshold>-0.8902750015258789</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 277 -0.25781527161598206</internalNodes>
          <leafValues>0.5719920992851257 -0.10508182644844055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 0.014904171228408813</internalNodes>
          <leafValues>-0.1254204511642456 0.31295520067214966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 -0.10036149621009827</internalNodes>
          <leafValues>0.2380136400461197 -0.1310625970363617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 687 0.011275839060544968</internalNodes>
          <leafValues>-0.08156513422727585 0.6921985745429993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 -0.00386129692196846</internalNodes>
          <leafValues>0.31679296493530273 -0.045223355293273926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.01085689663887024</internalNodes>
          <leafValues>-0.14237380027770996 0.2097768634557724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 -0.019199136644601822</internalNodes>
          <leafValues>-0.4035256803035736 0.0695759728550911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.003994844853878021</internalNodes>
          <leafValues>0.04465740919113159 -0.5036965012550354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 658 0.0013060634955763817</internalNodes>
          <leafValues>-0.06945646554231644 0.310019314289093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 853 0.002750617451965809</internalNodes>
          <leafValues>0.04629755765199661 -0.38724270462989807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.007800959050655365</internalNodes>
          <leafValues>0.16584667563438416 -0.12554022669792175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.0951305627822876</internalNodes>
          <leafValues>-0.09685847908258438 0.2907942533493042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.05811695381999016</internalNodes>
          <leafValues>-0.5212529897689819 0.051267802715301514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 0.01767028123140335</internalNodes>
          <leafValues>0.06288356333971024 -0.37173140048980713</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 695 -0.004280032590031624</internalNodes>
          <leafValues>0.3778623640537262 -0.05668027326464653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.003498045727610588</internalNodes>
          <leafValues>0.06483366340398788 -0.2949909567832947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 733 0.005632266402244568</internalNodes>
          <leafValues>-0.0727497860789299 0.30838051438331604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 518 -0.0010954886674880981</internalNodes>
          <leafValues>0.10774188488721848 -0.19678375124931335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 -0.053539566695690155</internalNodes>
          <leafValues>-0.395861953496933 0.042574819177389145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 836 0.005998745560646057</internalNodes>
          <leafValues>0.04536324739456177 -0.491333931684494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 788 -0.004083435982465744</internalNodes>
          <leafValues>-0.2293073832988739 0.08273389935493469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.012223772704601288</internalNodes>
          <leafValues>-0.08925183862447739 0.1877070814371109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.0012492891401052475</internalNodes>
          <leafValues>-0.10916263610124588 0.20658406615257263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 684 -0.038115184754133224</internalNodes>
          <leafValues>-0.6794400215148926 0.03028041310608387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.00290679931640625</internalNodes>
          <leafValues>-0.09493792057037354 0.2019769847393036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.08899843692779541</internalNodes>
          <leafValues>0.10952218621969223 -0.18834838271141052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 -0.003691580146551132</internalNodes>
          <leafValues>0.23481975495815277 -0.08933605998754501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.006242787465453148</internalNodes>
          <leafValues>0.03067142330110073 -0.5113881230354309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 710 -0.004721121862530708</internalNodes>
          <leafValues>0.2757711708545685 -0.06269684433937073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.0017401073127985</internalNodes>
          <leafValues>0.04866500571370125 -0.425622820854187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.0022198744118213654</internalNodes>
          <leafValues>-0.10138212144374847 0.18090206384658813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 0.0025200005620718002</internalNodes>
          <leafValues>-0.09451545029878616 0.1953849047422409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 799 0.002942906692624092</internalNodes>
          <leafValues>0.07026021182537079 -0.2547515332698822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 660 0.033681511878967285</internalNodes>
          <leafValues>0.03570585325360298 -0.4464256167411804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.21596336364746094</internalNodes>
          <leafValues>-0.3183116316795349 0.05087067559361458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.009260520339012146</internalNodes>
          <leafValues>0.058351967483758926 -0.2917204201221466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 -0.005998700857162476</internalNodes>
          <leafValues>0.1355910450220108 -0.1221393495798111</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.01892673596739769</internalNodes>
          <leafValues>-0.3669145703315735 0.057820066809654236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 753 0.03053760528564453</internalNodes>
          <leafValues>-0.0810680240392685 0.297907292842865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 732 0.0014538411051034927</internalNodes>
          <leafValues>-0.09372629970312119 0.19225552678108215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.012456763535737991</internalNodes>
          <leafValues>0.05308527499437332 -0.36026009917259216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 638 0.002407548949122429</internalNodes>
          <leafValues>-0.09710454940795898 0.19462502002716064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 783 0.009128887206315994</internalNodes>
          <leafValues>0.04553975164890289 -0.3785589039325714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 776 -0.041398048400878906</internalNodes>
          <leafValues>0.3068176209926605 -0.06056354194879532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 648 0.059835731983184814</internalNodes>
          <leafValues>-0.14682146906852722 0.12522749602794647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 510 0.08317205309867859</internalNodes>
          <leafValues>0.05158721283078194 -0.3696282207965851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.01586059108376503</internalNodes>
          <leafValues>-0.4979308247566223 0.035571109503507614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 0.0019934698939323425</internalNodes>
          <leafValues>-0.10828181356191635 0.15805493295192719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 666 -0.15085569024085999</internalNodes>
          <leafValues>-0.6343127489089966 0.0284920372068882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.0024261251091957092</internalNodes>
          <leafValues>-0.09719665348529816 0.18277311325073242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 749 -0.0030663758516311646</internalNodes>
          <leafValues>0.2756829857826233 -0.07761842757463455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.10365884751081467</internalNodes>
          <leafValues>0.626577615737915 -0.02563496120274067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 -0.0800694078207016</internalNodes>
          <leafValues>-0.47877025604248047 0.037656910717487335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.0018248329870402813</internalNodes>
          <leafValues>-0.41151344776153564 0.036030445247888565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 832 0.003786305896937847</internalNodes>
          <leafValues>0.03155975416302681 -0.4566171169281006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.3142213225364685</internalNodes>
          <leafValues>-0.24983182549476624 0.06364651024341583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.039804697036743164</internalNodes>
          <leafValues>0.0836305096745491 -0.2102142572402954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 721 -0.002759428694844246</internalNodes>
          <leafValues>0.28643083572387695 -0.06291475892066956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 567 0.0010196361690759659</internalNodes>
          <leafValues>-0.1110532283782959 0.14186255633831024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 495 -0.08709540218114853</internalNodes>
          <leafValues>-0.8402963876724243 0.019968457520008087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 778 -0.002785683609545231</internalNodes>
          <leafValues>0.3446190655231476 -0.05456770583987236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.003348568920046091</internalNodes>
          <leafValues>-0.4177645742893219 0.04214668646454811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 -0.002484640572220087</internalNodes>
          <leafValues>0.4091320335865021 -0.03975800424814224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.221925288438797</internalNodes>
          <leafValues>0.583541989326477 -0.024129383265972137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.03283197805285454</internalNodes>
          <leafValues>0.02668004482984543 -0.8317078351974487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 0.00566164031624794</internalNodes>
          <leafValues>0.044937387108802795 -0.324317067861557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 0.0017523951828479767</internalNodes>
          <leafValues>0.07153017818927765 -0.23565444350242615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 536 0.001673627644777298</internalNodes>
          <leafValues>-0.06676172465085983 0.2240239828824997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 620 -0.0005424963310360909</internalNodes>
          <leafValues>0.16282124817371368 -0.10801869630813599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 0.002942228689789772</internalNodes>
          <leafValues>0.028320178389549255 -0.536627471446991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 734 0.01414244994521141</internalNodes>
          <leafValues>0.02732936665415764 -0.5028486847877502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 724 0.0018190182745456696</internalNodes>
          <leafValues>-0.09326062351465225 0.15812689065933228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 538 -1.0379590094089508e-05</internalNodes>
          <leafValues>0.1579369157552719 -0.1269204318523407</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>83</maxWeakCount>
      <stageThreshold>-0.9109540581703186</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 88 -0.23435135185718536</internalNodes>
          <leafValues>0.6300578117370605 -0.08458114415407181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 762 0.07470892369747162</internalNodes>
          <leafValues>-0.09361512213945389 0.35647696256637573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 0.016992397606372833</internalNodes>
          <leafValues>-0.09601777791976929 0.28540611267089844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.01426425576210022</internalNodes>
          <leafValues>-0.12922504544258118 0.21393106877803802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 786 0.003092188388109207</internalNodes>
          <leafValues>0.047826897352933884 -0.3688715696334839</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 632 0.006566949188709259</internalNodes>
          <leafValues>-0.10337938368320465 0.2377299666404724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 743 -0.0007914798334240913</internalNodes>
          <leafValues>0.2243124097585678 -0.09953943639993668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.04342307150363922</internalNodes>
          <leafValues>-0.7087947726249695 0.04679512977600098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0018508527427911758</internalNodes>
          <leafValues>-0.26256081461906433 0.07147854566574097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 686 -0.0009251777082681656</internalNodes>
          <leafValues>0.18624036014080048 -0.10491722822189331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.07993833720684052</internalNodes>
          <leafValues>-0.47828543186187744 0.04528113827109337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 0.01422792673110962</internalNodes>
          <leafValues>-0.10285818576812744 0.22046524286270142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.08457547426223755</internalNodes>
          <leafValues>0.12501643598079681 -0.159441739320755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 692 0.0012680059298872948</internalNodes>
          <leafValues>-0.07686152309179306 0.25430944561958313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.009795784950256348</internalNodes>
          <leafValues>0.14360889792442322 -0.13276879489421844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.0688621997833252</internalNodes>
          <leafValues>-0.08545688539743423 0.24297241866588593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 679 -0.055332593619823456</internalNodes>
          <leafValues>-0.399736225605011 0.05754677578806877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 700 -0.017409496009349823</internalNodes>
          <leafValues>0.5476812720298767 -0.04356470704078674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.7400566339492798</internalNodes>
          <leafValues>0.6173381805419922 -0.02671024762094021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.3781927824020386</internalNodes>
          <leafValues>-0.46044668555259705 0.033442456275224686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.0011074859648942947</internalNodes>
          <leafValues>0.09346303343772888 -0.19239066541194916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 505 0.0039597852155566216</internalNodes>
          <leafValues>0.028199274092912674 -0.5365448594093323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 659 0.0015441421419382095</internalNodes>
          <leafValues>-0.0891907662153244 0.2235826998949051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.002457544207572937</internalNodes>
          <leafValues>0.1207989752292633 -0.1410875767469406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.03588082641363144</internalNodes>
          <leafValues>-0.5112968683242798 0.03303496912121773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 847 -0.0031943470239639282</internalNodes>
          <leafValues>-0.23143748939037323 0.07767163217067719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 727 -0.0012672245502471924</internalNodes>
          <leafValues>0.2611854076385498 -0.07146605104207993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 -0.020262548699975014</internalNodes>
          <leafValues>-0.33378759026527405 0.05044195428490639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.04164833948016167</internalNodes>
          <leafValues>-0.6196309328079224 0.02630748227238655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 592 0.01655108481645584</internalNodes>
          <leafValues>0.01996265910565853 -0.6590093374252319</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 589 -0.0027676112949848175</internalNodes>
          <leafValues>0.24361418187618256 -0.06806982308626175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.011046851053833961</internalNodes>
          <leafValues>-0.44919344782829285 0.034330423921346664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 764 -0.002724318765103817</internalNodes>
          <leafValues>0.3355428874492645 -0.052247632294893265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 636 -0.011539541184902191</internalNodes>
          <leafValues>0.22994372248649597 -0.06457262486219406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.006859529763460159</internalNodes>
          <leafValues>0.18558380007743835 -0.08370952308177948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.01594790816307068</internalNodes>
          <leafValues>-0.6825711131095886 0.024903036653995514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 641 0.0027275821194052696</internalNodes>
          <leafValues>0.026886653155088425 -0.4893055856227875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 -0.001334608532488346</internalNodes>
          <leafValues>0.23088371753692627 -0.07277508080005646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.09666691720485687</internalNodes>
          <leafValues>-0.5436356067657471 0.029586074873805046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.003566659986972809</internalNodes>
          <leafValues>0.1049751341342926 -0.13904942572116852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 708 -0.0897551029920578</internalNodes>
          <leafValues>0.45433124899864197 -0.03571338206529617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.03935378044843674</internalNodes>
          <leafValues>-0.3687135875225067 0.049600835889577866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 0.014037307351827621</internalNodes>
          <leafValues>-0.06748417019844055 0.28205111622810364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.13436943292617798</internalNodes>
          <leafValues>-0.06903357803821564 0.23317043483257294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.020416870713233948</internalNodes>
          <leafValues>-0.32322973012924194 0.05393029749393463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 0.004897750914096832</internalNodes>
          <leafValues>-0.06977586448192596 0.26552191376686096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 0.04716375470161438</internalNodes>
          <leafValues>-0.11568134278059006 0.16311419010162354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.2642267048358917</internalNodes>
          <leafValues>0.46415573358535767 -0.04346383363008499</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.004467913880944252</internalNodes>
          <leafValues>0.0585169643163681 -0.2918912470340729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.24716463685035706</internalNodes>
          <leafValues>-0.6347903609275818 0.022876959294080734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 0.04178168624639511</internalNodes>
          <leafValues>-0.03581756353378296 0.5205938220024109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 542 -0.001322152093052864</internalNodes>
          <leafValues>0.16586533188819885 -0.09251463413238525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.14522072672843933</internalNodes>
          <leafValues>-0.022145256400108337 0.7176240086555481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.00018736906349658966</internalNodes>
          <leafValues>0.09588887542486191 -0.1648268848657608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.08426754921674728</internalNodes>
          <leafValues>-0.5946829319000244 0.02343154512345791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 547 0.0050307512283325195</internalNodes>
          <leafValues>-0.09834179282188416 0.15849162638187408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 646 -0.006864963099360466</internalNodes>
          <leafValues>0.20843560993671417 -0.07485192269086838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 759 0.03484286367893219</internalNodes>
          <leafValues>0.034475069493055344 -0.4804973006248474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 0.12126296758651733</internalNodes>
          <leafValues>-0.0668177679181099 0.26168331503868103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 455 -0.0735401064157486</internalNodes>
          <leafValues>0.1376880556344986 -0.14010018110275269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.051394522190093994</internalNodes>
          <leafValues>-0.04906183108687401 0.36853915452957153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 645 -0.0027902238070964813</internalNodes>
          <leafValues>0.17884935438632965 -0.10130791366100311</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.016946587711572647</internalNodes>
          <leafValues>0.04844921454787254 -0.32773181796073914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 789 0.08277676999568939</internalNodes>
          <leafValues>-0.03937893360853195 0.4727928340435028</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 792 0.005351036787033081</internalNodes>
          <leafValues>0.08408182859420776 -0.21924340724945068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 493 -0.1289113461971283</internalNodes>
          <leafValues>-0.7196903824806213 0.020133651793003082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 739 0.07552093267440796</internalNodes>
          <leafValues>0.020616918802261353 -0.7118245959281921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 650 0.0007910020649433136</internalNodes>
          <leafValues>-0.11597928404808044 0.13837477564811707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.005911566317081451</internalNodes>
          <leafValues>0.07345588505268097 -0.21254557371139526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.009329430758953094</internalNodes>
          <leafValues>0.2183707058429718 -0.0724010318517685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.007467880845069885</internalNodes>
          <leafValues>0.36084863543510437 -0.0495101697742939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 -0.023560404777526855</internalNodes>
          <leafValues>0.668404221534729 -0.02394774742424488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.011387709528207779</internalNodes>
          <leafValues>-0.43497130274772644 0.03993728756904602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 665 -0.04231790825724602</internalNodes>
          <leafValues>-0.699977457523346 0.023182228207588196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.0036278069019317627</internalNodes>
          <leafValues>-0.07232283055782318 0.21573668718338013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.07903778553009033</internalNodes>
          <leafValues>0.5832744836807251 -0.023890597745776176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.0122738778591156</internalNodes>
          <leafValues>-0.25341880321502686 0.06374786049127579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.22496116161346436</internalNodes>
          <leafValues>0.84451824426651 -0.024013055488467216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 0.007331861183047295</internalNodes>
          <leafValues>0.03140873461961746 -0.714297354221344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 -0.0023951372131705284</internalNodes>
          <leafValues>0.2548980116844177 -0.06178745999932289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 806 0.0034678280353546143</internalNodes>
          <leafValues>0.060367144644260406 -0.2666451930999756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 656 -0.002569240517914295</internalNodes>
          <leafValues>0.25245243310928345 -0.06887442618608475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.0006938432343304157</internalNodes>
          <leafValues>-0.24270404875278473 0.06091664358973503</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>83</maxWeakCount>
      <stageThreshold>-0.9129366278648376</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 289 -0.1703084111213684</internalNodes>
          <leafValues>0.5429016947746277 -0.1752677708864212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 757 -0.07874654233455658</internalNodes>
          <leafValues>0.3985424041748047 -0.07937301695346832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.4848400354385376</internalNodes>
          <leafValues>0.5093244314193726 -0.05492622032761574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 690 -0.0012316303327679634</internalNodes>
          <leafValues>0.23122337460517883 -0.10611125081777573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 622 -0.009326303377747536</internalNodes>
          <leafValues>0.48803743720054626 -0.05215885117650032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.0034806355834007263</internalNodes>
          <leafValues>-0.09872128069400787 0.2104540318250656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.004979640245437622</internalNodes>
          <leafValues>-0.07888831198215485 0.2808501422405243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.0016479305922985077</internalNodes>
          <leafValues>-0.24238033592700958 0.08243361860513687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 0.016876593232154846</internalNodes>
          <leafValues>-0.07581788301467896 0.26057320833206177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.0034389160573482513</internalNodes>
          <leafValues>0.2585170865058899 -0.060650117695331573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.0020284503698349</internalNodes>
          <leafValues>0.06725376844406128 -0.24784637987613678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 811 -0.0015966715291142464</internalNodes>
          <leafValues>-0.41119250655174255 0.0407315157353878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.0028137750923633575</internalNodes>
          <leafValues>-0.10194442421197891 0.1677316576242447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 0.028020791709423065</internalNodes>
          <leafValues>0.02860068902373314 -0.6036027669906616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 793 0.003122156485915184</internalNodes>
          <leafValues>0.05226368457078934 -0.31056690216064453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.27297067642211914</internalNodes>
          <leafValues>0.02272881753742695 -0.7937257289886475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.03777052462100983</internalNodes>
          <leafValues>0.03943540155887604 -0.4303680658340454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.008294790983200073</internalNodes>
          <leafValues>0.05366225913167 -0.3182661235332489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 696 0.00588512048125267</internalNodes>
          <leafValues>-0.04853857308626175 0.326151579618454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.04222571849822998</internalNodes>
          <leafValues>0.03951844200491905 -0.424557626247406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 780 -0.07331860810518265</internalNodes>
          <leafValues>0.41685232520103455 -0.039193302392959595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 496 0.003861859440803528</internalNodes>
          <leafValues>-0.08246217668056488 0.23053759336471558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 -0.029756180942058563</internalNodes>
          <leafValues>-0.3853638768196106 0.053419485688209534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 601 -0.020578261464834213</internalNodes>
          <leafValues>-0.32697105407714844 0.04495295509696007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.007425826042890549</internalNodes>
          <leafValues>0.1695479154586792 -0.08751866966485977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 -0.00031800568103790283</internalNodes>
          <leafValues>0.12139958888292313 -0.15262798964977264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.09758651256561279</internalNodes>
          <leafValues>-0.5371041893959045 0.026518093422055244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 0.0004229554906487465</internalNodes>
          <leafValues>0.0729161873459816 -0.22303199768066406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.004169214516878128</internalNodes>
          <leafValues>0.2660338878631592 -0.06175897270441055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.004917130805552006</internalNodes>
          <leafValues>-0.6053095459938049 0.02759043127298355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 683 -0.0012469887733459473</internalNodes>
          <leafValues>0.1804400533437729 -0.09281206130981445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 676 -0.019714567810297012</internalNodes>
          <leafValues>-0.6136249899864197 0.027239860966801643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 735 0.0025848932564258575</internalNodes>
          <leafValues>-0.05666109174489975 0.28058308362960815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 825 0.0013367757201194763</internalNodes>
          <leafValues>0.08287633210420609 -0.19014157354831696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 729 0.06625783443450928</internalNodes>
          <leafValues>0.024184677749872208 -0.6189414262771606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 795 -0.008342353627085686</internalNodes>
          <leafValues>-0.47571665048599243 0.03570311516523361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.02350582927465439</internalNodes>
          <leafValues>0.17225496470928192 -0.09779826551675797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.0022814571857452393</internalNodes>
          <leafValues>-0.09217691421508789 0.18539366126060486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 0.002269662916660309</internalNodes>
          <leafValues>-0.08772404491901398 0.16565781831741333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.0104592964053154</internalNodes>
          <leafValues>0.051334552466869354 -0.31125351786613464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.032650262117385864</internalNodes>
          <leafValues>-0.13400107622146606 0.1369609534740448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.08204667270183563</internalNodes>
          <leafValues>-0.7107512354850769 0.019619503989815712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 688 0.004738420248031616</internalNodes>
          <leafValues>-0.06526254862546921 0.29264429211616516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.19847527146339417</internalNodes>
          <leafValues>0.6628374457359314 -0.022268248721957207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.007742449641227722</internalNodes>
          <leafValues>-0.14528551697731018 0.13158796727657318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 432 -0.07258333265781403</internalNodes>
          <leafValues>-0.36312729120254517 0.045691847801208496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 0.029889822006225586</internalNodes>
          <leafValues>-0.08370520174503326 0.20265528559684753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0006187534891068935</internalNodes>
          <leafValues>-0.2686378061771393 0.06307976692914963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 -0.002584129571914673</internalNodes>
          <leafValues>0.1516105979681015 -0.11027727276086807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.0054379962384700775</internalNodes>
          <leafValues>-0.04562390595674515 0.33907240629196167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 771 0.013017997145652771</internalNodes>
          <leafValues>-0.13447725772857666 0.1372009664773941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 653 -0.08320366591215134</internalNodes>
          <leafValues>-0.5204064249992371 0.028485162183642387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 -0.0044614579528570175</internalNodes>
          <leafValues>0.21676014363765717 -0.0833517387509346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 490 0.006861846894025803</internalNodes>
          <leafValues>-0.08871591836214066 0.2345418483018875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.021739214658737183</internalNodes>
          <leafValues>0.026467569172382355 -0.6234889030456543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 723 -0.007193753495812416</internalNodes>
          <leafValues>0.3525789976119995 -0.05086447298526764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 821 -0.0018513724207878113</internalNodes>
          <leafValues>-0.2042761594057083 0.0755930095911026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.045830138027668</internalNodes>
          <leafValues>0.02068832516670227 -0.7589880228042603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.16129767894744873</internalNodes>
          <leafValues>-0.6414135694503784 0.018446529284119606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 509 0.1432170271873474</internalNodes>
          <leafValues>-0.051243871450424194 0.3221200704574585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 763 0.08684618771076202</internalNodes>
          <leafValues>-0.04729456827044487 0.33914557099342346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 -0.059186965227127075</internalNodes>
          <leafValues>0.27528947591781616 -0.07498911023139954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 539 0.03357028216123581</internalNodes>
          <leafValues>0.03990403935313225 -0.45827990770339966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 844 0.00420389324426651</internalNodes>
          <leafValues>0.023428231477737427 -0.5478957891464233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.08036473393440247</internalNodes>
          <leafValues>0.7404306530952454 -0.024250930175185204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 532 -0.0007199961692094803</internalNodes>
          <leafValues>0.1480455994606018 -0.09804493933916092</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.05897373706102371</internalNodes>
          <leafValues>0.022099746391177177 -0.669164776802063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 0.05089275538921356</internalNodes>
          <leafValues>0.031335871666669846 -0.4365469813346863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.0009065903723239899</internalNodes>
          <leafValues>0.22969304025173187 -0.0739557296037674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.20566672086715698</internalNodes>
          <leafValues>-0.03475702181458473 0.45508429408073425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.08497924357652664</internalNodes>
          <leafValues>0.33081087470054626 -0.04083026945590973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.22373448312282562</internalNodes>
          <leafValues>0.8600629568099976 -0.016498489305377007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.001962624490261078</internalNodes>
          <leafValues>0.10647427290678024 -0.1683805286884308</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 0.04870656132698059</internalNodes>
          <leafValues>-0.05498409643769264 0.3092593252658844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 0.005257461220026016</internalNodes>
          <leafValues>-0.06229614466428757 0.2386024296283722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.002922285348176956</internalNodes>
          <leafValues>0.051623791456222534 -0.2848464250564575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.011968493461608887</internalNodes>
          <leafValues>0.1700877547264099 -0.08506141602993011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.11160328984260559</internalNodes>
          <leafValues>0.03292236104607582 -0.49788060784339905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.0023643188178539276</internalNodes>
          <leafValues>0.1656598001718521 -0.09493406116962433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 681 0.0015194248408079147</internalNodes>
          <leafValues>-0.05470524728298187 0.26343485713005066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 848 0.001552259549498558</internalNodes>
          <leafValues>0.06682712584733963 -0.24159561097621918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.02630920521914959</internalNodes>
          <leafValues>-0.6615051627159119 0.02006804756820202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 0.004499787464737892</internalNodes>
          <leafValues>0.02812081389129162 -0.49775007367134094</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>88</maxWeakCount>
      <stageThreshold>-0.9101789593696594</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 141 -0.24212327599525452</internalNodes>
          <leafValues>0.6140808463096619 -0.05254963040351868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 0.011549212038516998</internalNodes>
          <leafValues>-0.16890805959701538 0.2456691712141037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.013463005423545837</internalNodes>
          <leafValues>-0.1308535784482956 0.22281576693058014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 0.009517021477222443</internalNodes>
          <leafValues>-0.14063505828380585 0.16295282542705536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.009663887321949005</internalNodes>
          <leafValues>-0.10331769287586212 0.2680244743824005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 -0.003992253914475441</internalNodes>
          <leafValues>0.21534569561481476 -0.09209088981151581</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 0.0020540542900562286</internalNodes>
          <leafValues>-0.10408328473567963 0.1940351128578186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 0.008095324039459229</internalNodes>
          <leafValues>-0.11420182883739471 0.15555189549922943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 741 0.01461261510848999</internalNodes>
          <leafValues>-0.011814175173640251 0.6011046767234802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 820 0.0018223347142338753</internalNodes>
          <leafValues>0.05751534551382065 -0.3492874503135681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.012256111949682236</internalNodes>
          <leafValues>0.3752474784851074 -0.055922411382198334</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 -0.01417570561170578</internalNodes>
          <leafValues>0.17039266228675842 -0.11020165681838989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.04789351299405098</internalNodes>
          <leafValues>-0.4655301868915558 0.042367976158857346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.000815119594335556</internalNodes>
          <leafValues>-0.18478208780288696 0.09955843538045883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.0016619246453046799</internalNodes>
          <leafValues>0.14086300134658813 -0.10923491418361664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.17070305347442627</internalNodes>
          <leafValues>-0.286337673664093 0.06349030137062073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 -0.1956886649131775</internalNodes>
          <leafValues>0.9177376627922058 -0.019218986853957176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 515 0.0007678912952542305</internalNodes>
          <leafValues>-0.0826791524887085 0.1872168630361557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 -0.024360593408346176</internalNodes>
          <leafValues>-0.4383954405784607 0.047819241881370544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 817 -0.004086896777153015</internalNodes>
          <leafValues>-0.20929434895515442 0.07196857780218124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.002047831192612648</internalNodes>
          <leafValues>-0.19342947006225586 0.07867120951414108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 0.0014896038919687271</internalNodes>
          <leafValues>-0.07438752800226212 0.19665785133838654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 709 0.005336470901966095</internalNodes>
          <leafValues>-0.09596651047468185 0.17787235975265503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 782 -0.002537952736020088</internalNodes>
          <leafValues>-0.2966429889202118 0.06039290502667427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 701 -0.0012146346271038055</internalNodes>
          <leafValues>0.19786188006401062 -0.0833297148346901</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.021234270185232162</internalNodes>
          <leafValues>-0.455034077167511 0.04062715545296669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 522 -0.13610169291496277</internalNodes>
          <leafValues>0.28265225887298584 -0.0625302791595459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 837 0.0017132461071014404</internalNodes>
          <leafValues>0.08503179252147675 -0.19810797274112701</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.05714327096939087</internalNodes>
          <leafValues>0.03863044083118439 -0.4112448990345001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.04312676191329956</internalNodes>
          <leafValues>-0.0317513532936573 0.5092703700065613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 0.022744856774806976</internalNodes>
          <leafValues>0.045490674674510956 -0.4437459707260132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 674 -0.004362143576145172</internalNodes>
          <leafValues>-0.20847278833389282 0.07134490460157394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 677 -0.037036120891571045</internalNodes>
          <leafValues>0.3285191059112549 -0.06038696691393852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 644 0.0677931159734726</internalNodes>
          <leafValues>-0.08321434259414673 0.18494416773319244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.0007493458688259125</internalNodes>
          <leafValues>-0.07480309903621674 0.23420415818691254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 -0.04095679521560669</internalNodes>
          <leafValues>0.3317318856716156 -0.04965267702937126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.05633018910884857</internalNodes>
          <leafValues>-0.5934862494468689 0.027023540809750557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.007805474102497101</internalNodes>
          <leafValues>-0.07086523622274399 0.23806564509868622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.08373808860778809</internalNodes>
          <leafValues>0.4604358673095703 -0.03559377044439316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 731 0.01780661940574646</internalNodes>
          <leafValues>0.06244462728500366 -0.30955788493156433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 682 -0.002006739377975464</internalNodes>
          <leafValues>0.1674232929944992 -0.099049873650074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 598 0.025472387671470642</internalNodes>
          <leafValues>0.044512663036584854 -0.471608430147171</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 0.001545596867799759</internalNodes>
          <leafValues>-0.08506197482347488 0.1759198158979416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 516 -0.0026016533374786377</internalNodes>
          <leafValues>0.18020805716514587 -0.07101015746593475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.0171726755797863</internalNodes>
          <leafValues>-0.7543064951896667 0.01979292742908001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 668 0.003696706146001816</internalNodes>
          <leafValues>-0.07331785559654236 0.20026373863220215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 -0.01015251874923706</internalNodes>
          <leafValues>0.08217722177505493 -0.17181752622127533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 775 -0.02060435712337494</internalNodes>
          <leafValues>0.22931815683841705 -0.06514899432659149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 609 -0.012666173279285431</internalNodes>
          <leafValues>-0.3759787380695343 0.042175695300102234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 725 0.004037104547023773</internalNodes>
          <leafValues>-0.09781345725059509 0.14592984318733215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 0.00570577010512352</internalNodes>
          <leafValues>-0.08122497797012329 0.2039952576160431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 0.0024124830961227417</internalNodes>
          <leafValues>-0.07763974368572235 0.2040226310491562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 500 0.004439189098775387</internalNodes>
          <leafValues>0.02271411195397377 -0.6732434034347534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 0.004132937639951706</internalNodes>
          <leafValues>-0.026877690106630325 0.7097687721252441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 619 0.005305759608745575</internalNodes>
          <leafValues>-0.06291066110134125 0.21520158648490906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.03778555616736412</internalNodes>
          <leafValues>-0.4912447929382324 0.03027593344449997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 597 0.020347919315099716</internalNodes>
          <leafValues>0.015052645467221737 -0.8500210642814636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.0006129015237092972</internalNodes>
          <leafValues>0.10880278795957565 -0.1294328272342682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 664 0.0007500080391764641</internalNodes>
          <leafValues>-0.09218596667051315 0.17024563252925873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 658 -0.0008469428867101669</internalNodes>
          <leafValues>0.20603127777576447 -0.07602425664663315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0376775860786438</internalNodes>
          <leafValues>-0.0338154099881649 0.469289094209671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.12853500247001648</internalNodes>
          <leafValues>0.185838520526886 -0.07642598450183868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.002490788698196411</internalNodes>
          <leafValues>0.0678868517279625 -0.2843426465988159</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 0.00751090794801712</internalNodes>
          <leafValues>-0.09029818326234818 0.17839315533638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 693 -0.018179891631007195</internalNodes>
          <leafValues>-0.4816102683544159 0.03273700922727585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.012545555830001831</internalNodes>
          <leafValues>-0.18632957339286804 0.07807284593582153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.11445704102516174</internalNodes>
          <leafValues>0.28943097591400146 -0.05547026917338371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.0937010645866394</internalNodes>
          <leafValues>-0.6085817217826843 0.029992762953042984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.014025337994098663</internalNodes>
          <leafValues>-0.28095391392707825 0.049290258437395096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 828 0.0006221313960850239</internalNodes>
          <leafValues>0.057214394211769104 -0.2447037696838379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 777 -0.0013837013393640518</internalNodes>
          <leafValues>0.19015583395957947 -0.08203741908073425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 0.009542010724544525</internalNodes>
          <leafValues>0.03612475097179413 -0.35726025700569153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 768 -0.001895686611533165</internalNodes>
          <leafValues>0.19622023403644562 -0.07112885266542435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.035750359296798706</internalNodes>
          <leafValues>-0.042921364307403564 0.3365241289138794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.11309623718261719</internalNodes>
          <leafValues>0.01888171210885048 -0.8530550599098206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.0071654487401247025</internalNodes>
          <leafValues>0.22385770082473755 -0.07967625558376312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 808 0.07968521118164062</internalNodes>
          <leafValues>-0.018595898523926735 0.7363787293434143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.021945759654045105</internalNodes>
          <leafValues>0.2791794538497925 -0.04539971426129341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 824 0.0016636261716485023</internalNodes>
          <leafValues>0.05234602466225624 -0.27349650859832764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.03900029510259628</internalNodes>
          <leafValues>-0.3793894648551941 0.03514694422483444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 781 0.051408275961875916</internalNodes>
          <leafValues>0.053865835070610046 -0.24647000432014465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 550 0.003287486732006073</internalNodes>
          <leafValues>-0.0818418338894844 0.17225401103496552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 -0.013604989275336266</internalNodes>
          <leafValues>-0.47687092423439026 0.029147395864129066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 511 -0.3176559507846832</internalNodes>
          <leafValues>-0.7026815414428711 0.017944196239113808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 0.010067939758300781</internalNodes>
          <leafValues>-0.07015997171401978 0.231741264462471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.07412277162075043</internalNodes>
          <leafValues>0.029835829511284828 -0.5553168654441833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 796 0.0445893220603466</internalNodes>
          <leafValues>0.013890945352613926 -0.8373588919639587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.0025355666875839233</internalNodes>
          <leafValues>0.1576348841190338 -0.09276272356510162</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 7 -1.</_>
        <_>1 0 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 8 -1.</_>
        <_>1 0 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 1 -1.</_>
        <_>2 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 9 20 -1.</_>
        <_>3 0 3 20 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 12 -1.</_>
        <_>0 0 5 6 2.</_>
        <_>5 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 18 -1.</_>
        <_>0 0 6 9 2.</_>
        <_>6 9 6 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 11 -1.</_>
        <_>6 0 6 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 13 4 -1.</_>
        <_>0 2 13 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 17 12 -1.</_>
        <_>0 6 17 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 8 -1.</_>
        <_>0 4 20 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 4 14 -1.</_>
        <_>0 1 2 7 2.</_>
        <_>2 8 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 8 4 -1.</_>
        <_>4 1 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 3 -1.</_>
        <_>5 1 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 12 -1.</_>
        <_>5 1 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 18 2 -1.</_>
        <_>6 1 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 13 3 -1.</_>
        <_>0 2 13 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 2 -1.</_>
        <_>1 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 9 4 -1.</_>
        <_>3 2 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 3 15 -1.</_>
        <_>0 7 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 17 -1.</_>
        <_>3 2 3 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 10 4 -1.</_>
        <_>5 2 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 16 18 -1.</_>
        <_>0 11 16 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 1 10 -1.</_>
        <_>0 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 16 12 -1.</_>
        <_>8 3 8 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 9 15 -1.</_>
        <_>3 4 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 8 5 -1.</_>
        <_>4 4 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 12 16 -1.</_>
        <_>0 12 12 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 10 1 -1.</_>
        <_>5 5 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 12 1 -1.</_>
        <_>6 5 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 18 14 -1.</_>
        <_>6 5 6 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 18 9 -1.</_>
        <_>6 6 6 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 14 12 -1.</_>
        <_>0 7 7 6 2.</_>
        <_>7 13 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 5 -1.</_>
        <_>9 7 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 3 3 -1.</_>
        <_>1 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 12 12 -1.</_>
        <_>6 8 6 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 9 9 -1.</_>
        <_>3 10 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 14 10 -1.</_>
        <_>0 10 7 5 2.</_>
        <_>7 15 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 2 1 -1.</_>
        <_>1 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 20 5 -1.</_>
        <_>10 12 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 14 3 -1.</_>
        <_>0 13 14 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 2 2 -1.</_>
        <_>0 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 5 4 -1.</_>
        <_>0 15 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 17 2 -1.</_>
        <_>0 14 17 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 18 3 -1.</_>
        <_>0 14 18 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 1 4 -1.</_>
        <_>0 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 12 5 -1.</_>
        <_>4 15 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 14 2 -1.</_>
        <_>0 16 14 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 10 4 -1.</_>
        <_>0 16 5 2 2.</_>
        <_>5 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 15 2 -1.</_>
        <_>5 18 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 2 1 -1.</_>
        <_>1 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 12 1 -1.</_>
        <_>4 19 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 6 -1.</_>
        <_>1 0 1 3 2.</_>
        <_>2 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 6 -1.</_>
        <_>2 0 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 1 14 -1.</_>
        <_>1 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 17 -1.</_>
        <_>2 0 1 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 3 2 -1.</_>
        <_>1 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 9 1 -1.</_>
        <_>4 0 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 20 -1.</_>
        <_>4 0 3 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 18 2 -1.</_>
        <_>7 0 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 18 18 -1.</_>
        <_>7 0 6 18 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 16 2 -1.</_>
        <_>1 0 8 1 2.</_>
        <_>9 1 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 16 4 -1.</_>
        <_>1 0 8 2 2.</_>
        <_>9 2 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 9 12 -1.</_>
        <_>1 6 9 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 15 -1.</_>
        <_>1 5 12 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 18 6 -1.</_>
        <_>1 2 18 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 2 1 -1.</_>
        <_>2 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 8 13 -1.</_>
        <_>5 1 4 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 5 15 -1.</_>
        <_>1 6 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 10 9 -1.</_>
        <_>6 1 5 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 17 18 -1.</_>
        <_>1 10 17 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 18 15 -1.</_>
        <_>1 6 18 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 11 2 -1.</_>
        <_>1 3 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 3 13 -1.</_>
        <_>2 3 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 12 1 -1.</_>
        <_>5 3 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 12 4 -1.</_>
        <_>5 3 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 2 8 -1.</_>
        <_>1 4 1 4 2.</_>
        <_>2 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 8 1 -1.</_>
        <_>5 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 7 12 -1.</_>
        <_>1 8 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 8 12 -1.</_>
        <_>1 8 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 17 16 -1.</_>
        <_>1 12 17 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 2 4 -1.</_>
        <_>2 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 15 1 -1.</_>
        <_>6 5 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 2 8 -1.</_>
        <_>1 6 1 4 2.</_>
        <_>2 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 15 14 -1.</_>
        <_>6 6 5 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 8 9 -1.</_>
        <_>1 9 8 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 3 12 -1.</_>
        <_>1 11 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 11 -1.</_>
        <_>7 7 6 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 2 2 -1.</_>
        <_>1 8 1 1 2.</_>
        <_>2 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 18 5 -1.</_>
        <_>7 8 6 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 18 6 -1.</_>
        <_>7 9 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 14 10 -1.</_>
        <_>1 9 7 5 2.</_>
        <_>8 14 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 3 2 -1.</_>
        <_>2 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 9 7 -1.</_>
        <_>4 10 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 18 6 -1.</_>
        <_>7 10 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 18 7 -1.</_>
        <_>7 10 6 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 2 2 -1.</_>
        <_>1 11 1 1 2.</_>
        <_>2 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 1 8 -1.</_>
        <_>1 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 6 6 -1.</_>
        <_>1 11 3 3 2.</_>
        <_>4 14 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 10 4 -1.</_>
        <_>6 12 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 2 4 -1.</_>
        <_>1 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 14 3 -1.</_>
        <_>8 14 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 18 1 -1.</_>
        <_>10 14 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 10 5 -1.</_>
        <_>6 15 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 16 12 4 -1.</_>
        <_>1 16 6 2 2.</_>
        <_>7 18 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 17 3 2 -1.</_>
        <_>2 17 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 4 1 -1.</_>
        <_>4 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 2 -1.</_>
        <_>6 0 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 6 -1.</_>
        <_>6 0 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 16 1 -1.</_>
        <_>10 0 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 9 6 -1.</_>
        <_>2 3 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 2 6 -1.</_>
        <_>3 1 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 15 1 -1.</_>
        <_>7 1 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 10 15 -1.</_>
        <_>7 1 5 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 17 16 -1.</_>
        <_>2 9 17 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 2 2 -1.</_>
        <_>3 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 6 4 -1.</_>
        <_>4 2 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 12 1 -1.</_>
        <_>6 2 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 8 8 -1.</_>
        <_>6 2 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 10 12 -1.</_>
        <_>2 2 5 6 2.</_>
        <_>7 8 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 10 8 -1.</_>
        <_>7 2 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 6 14 -1.</_>
        <_>5 3 3 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 12 1 -1.</_>
        <_>6 3 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 15 1 -1.</_>
        <_>7 3 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 18 1 -1.</_>
        <_>8 3 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 12 1 -1.</_>
        <_>6 4 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 12 2 -1.</_>
        <_>6 4 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 18 7 -1.</_>
        <_>11 4 9 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 6 1 -1.</_>
        <_>4 5 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 2 6 -1.</_>
        <_>3 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 2 2 -1.</_>
        <_>3 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 2 4 -1.</_>
        <_>3 7 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 2 4 -1.</_>
        <_>2 9 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 2 4 -1.</_>
        <_>2 8 1 2 2.</_>
        <_>3 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 2 12 -1.</_>
        <_>2 8 1 6 2.</_>
        <_>3 14 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 15 10 -1.</_>
        <_>7 8 5 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 2 2 -1.</_>
        <_>3 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 2 6 -1.</_>
        <_>2 9 1 3 2.</_>
        <_>3 12 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 6 8 -1.</_>
        <_>4 9 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 2 1 -1.</_>
        <_>3 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 4 10 -1.</_>
        <_>2 15 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 10 10 -1.</_>
        <_>2 10 5 5 2.</_>
        <_>7 15 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 18 4 -1.</_>
        <_>8 10 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 18 5 -1.</_>
        <_>8 10 6 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 9 8 -1.</_>
        <_>5 11 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 18 1 -1.</_>
        <_>8 11 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 18 4 -1.</_>
        <_>8 11 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 3 1 -1.</_>
        <_>3 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 9 7 -1.</_>
        <_>5 12 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 8 2 -1.</_>
        <_>6 13 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 11 2 -1.</_>
        <_>2 15 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 2 4 -1.</_>
        <_>2 15 1 2 2.</_>
        <_>3 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 12 2 -1.</_>
        <_>6 15 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 8 3 -1.</_>
        <_>2 16 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 4 2 -1.</_>
        <_>2 17 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 15 3 -1.</_>
        <_>2 17 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 18 2 2 -1.</_>
        <_>3 18 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 18 14 2 -1.</_>
        <_>2 18 7 1 2.</_>
        <_>9 19 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 1 16 -1.</_>
        <_>3 8 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 4 1 -1.</_>
        <_>5 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 6 7 -1.</_>
        <_>5 0 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 9 9 -1.</_>
        <_>6 0 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 9 5 -1.</_>
        <_>6 1 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 6 9 -1.</_>
        <_>6 1 3 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 9 9 -1.</_>
        <_>6 1 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 6 4 -1.</_>
        <_>5 2 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 9 7 -1.</_>
        <_>6 2 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 12 4 -1.</_>
        <_>7 2 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 15 1 -1.</_>
        <_>8 2 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 15 4 -1.</_>
        <_>8 2 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 12 12 -1.</_>
        <_>3 8 12 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 6 4 -1.</_>
        <_>5 3 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 12 4 -1.</_>
        <_>7 3 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 12 4 -1.</_>
        <_>3 3 6 2 2.</_>
        <_>9 5 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 12 1 -1.</_>
        <_>7 4 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 12 2 -1.</_>
        <_>3 5 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 9 2 -1.</_>
        <_>6 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 2 5 -1.</_>
        <_>4 6 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 6 9 -1.</_>
        <_>6 6 3 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 7 2 -1.</_>
        <_>3 7 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 2 5 -1.</_>
        <_>4 7 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 6 13 -1.</_>
        <_>5 7 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 1 2 -1.</_>
        <_>3 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 3 1 -1.</_>
        <_>4 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 2 2 -1.</_>
        <_>4 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 6 10 -1.</_>
        <_>5 9 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 15 9 -1.</_>
        <_>8 9 5 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 10 3 -1.</_>
        <_>3 10 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 15 7 -1.</_>
        <_>8 10 5 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 10 6 -1.</_>
        <_>3 13 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 12 6 -1.</_>
        <_>3 13 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 2 2 -1.</_>
        <_>3 11 1 1 2.</_>
        <_>4 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 3 2 -1.</_>
        <_>3 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 14 6 -1.</_>
        <_>3 11 7 3 2.</_>
        <_>10 14 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 11 8 -1.</_>
        <_>3 15 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 12 6 -1.</_>
        <_>3 17 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 6 2 -1.</_>
        <_>6 15 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 16 2 2 -1.</_>
        <_>3 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 13 3 -1.</_>
        <_>3 18 13 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 18 1 2 -1.</_>
        <_>3 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 18 2 2 -1.</_>
        <_>3 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 19 2 1 -1.</_>
        <_>4 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 2 18 -1.</_>
        <_>5 0 1 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 12 1 -1.</_>
        <_>8 0 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 12 7 -1.</_>
        <_>8 0 4 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 5 9 -1.</_>
        <_>4 3 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 11 10 -1.</_>
        <_>4 5 11 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 12 16 -1.</_>
        <_>4 8 12 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 6 3 -1.</_>
        <_>6 1 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 8 13 -1.</_>
        <_>8 1 4 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 12 14 -1.</_>
        <_>8 1 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 4 3 -1.</_>
        <_>6 2 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 12 4 -1.</_>
        <_>8 2 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 10 4 -1.</_>
        <_>4 2 5 2 2.</_>
        <_>9 4 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 15 6 -1.</_>
        <_>9 2 5 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 8 18 -1.</_>
        <_>4 11 8 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 10 18 -1.</_>
        <_>4 11 10 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 4 2 -1.</_>
        <_>6 3 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 4 10 -1.</_>
        <_>4 3 2 5 2.</_>
        <_>6 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 8 1 -1.</_>
        <_>8 3 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 12 3 -1.</_>
        <_>8 3 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 10 2 -1.</_>
        <_>4 3 5 1 2.</_>
        <_>9 4 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 13 15 -1.</_>
        <_>4 8 13 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 4 4 -1.</_>
        <_>4 4 2 2 2.</_>
        <_>6 6 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 12 1 -1.</_>
        <_>8 4 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 8 12 -1.</_>
        <_>4 8 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 11 16 -1.</_>
        <_>4 12 11 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 6 2 -1.</_>
        <_>6 5 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 4 13 -1.</_>
        <_>6 5 2 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 9 2 -1.</_>
        <_>7 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 9 3 -1.</_>
        <_>7 5 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 12 13 -1.</_>
        <_>8 5 4 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 10 2 -1.</_>
        <_>4 6 10 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 7 9 -1.</_>
        <_>4 9 7 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 14 12 -1.</_>
        <_>4 11 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 2 4 -1.</_>
        <_>4 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 6 8 -1.</_>
        <_>7 9 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 10 3 -1.</_>
        <_>4 10 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 2 4 -1.</_>
        <_>4 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 15 3 -1.</_>
        <_>9 10 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 6 4 -1.</_>
        <_>4 12 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 8 2 -1.</_>
        <_>8 11 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 2 4 -1.</_>
        <_>4 14 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 6 3 -1.</_>
        <_>7 12 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 2 4 -1.</_>
        <_>4 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 10 3 -1.</_>
        <_>9 13 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 12 4 -1.</_>
        <_>4 18 12 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 4 2 -1.</_>
        <_>5 0 2 1 2.</_>
        <_>7 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 6 5 -1.</_>
        <_>7 0 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 6 2 -1.</_>
        <_>5 1 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 8 2 -1.</_>
        <_>5 1 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 11 2 -1.</_>
        <_>5 1 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 13 20 -1.</_>
        <_>5 10 13 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 15 9 -1.</_>
        <_>5 3 15 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 1 15 -1.</_>
        <_>5 6 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 2 12 -1.</_>
        <_>5 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 6 6 -1.</_>
        <_>7 1 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 7 15 -1.</_>
        <_>5 6 7 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 6 2 -1.</_>
        <_>7 2 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 4 3 -1.</_>
        <_>7 2 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 4 4 -1.</_>
        <_>7 2 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 4 8 -1.</_>
        <_>5 2 2 4 2.</_>
        <_>7 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 9 12 -1.</_>
        <_>8 2 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 13 18 -1.</_>
        <_>5 8 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 15 16 -1.</_>
        <_>5 10 15 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 3 3 -1.</_>
        <_>6 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 9 5 -1.</_>
        <_>8 3 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 9 9 -1.</_>
        <_>8 3 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 7 6 -1.</_>
        <_>5 5 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 11 3 -1.</_>
        <_>5 4 11 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 2 -1.</_>
        <_>7 4 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 2 -1.</_>
        <_>5 4 3 1 2.</_>
        <_>8 5 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 9 4 -1.</_>
        <_>8 4 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 12 2 -1.</_>
        <_>9 4 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 12 3 -1.</_>
        <_>9 4 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 10 4 -1.</_>
        <_>5 4 5 2 2.</_>
        <_>10 6 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 14 8 -1.</_>
        <_>12 4 7 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 6 8 -1.</_>
        <_>7 5 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 12 14 -1.</_>
        <_>9 5 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 14 3 -1.</_>
        <_>12 5 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 9 6 -1.</_>
        <_>5 7 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 11 4 -1.</_>
        <_>5 7 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 4 6 -1.</_>
        <_>5 6 2 3 2.</_>
        <_>7 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 12 3 -1.</_>
        <_>9 6 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 7 9 -1.</_>
        <_>5 9 7 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 10 8 -1.</_>
        <_>5 7 5 4 2.</_>
        <_>10 11 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 2 -1.</_>
        <_>7 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 4 5 -1.</_>
        <_>7 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 1 6 -1.</_>
        <_>5 11 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 6 -1.</_>
        <_>8 9 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 12 9 -1.</_>
        <_>9 9 4 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 3 -1.</_>
        <_>5 10 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 10 4 -1.</_>
        <_>10 10 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 6 3 -1.</_>
        <_>5 11 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 10 10 -1.</_>
        <_>5 15 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 2 2 -1.</_>
        <_>5 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 6 2 -1.</_>
        <_>8 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 8 3 -1.</_>
        <_>5 12 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 11 6 -1.</_>
        <_>5 14 11 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 2 4 -1.</_>
        <_>5 14 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 12 5 -1.</_>
        <_>9 12 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 6 3 -1.</_>
        <_>5 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 19 10 1 -1.</_>
        <_>10 19 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 19 15 1 -1.</_>
        <_>10 19 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 7 4 -1.</_>
        <_>6 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 6 -1.</_>
        <_>6 2 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 9 -1.</_>
        <_>6 3 14 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 3 5 -1.</_>
        <_>7 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 6 4 -1.</_>
        <_>8 1 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 6 5 -1.</_>
        <_>8 1 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 3 2 -1.</_>
        <_>6 2 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 12 18 -1.</_>
        <_>6 1 6 9 2.</_>
        <_>12 10 6 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 7 6 -1.</_>
        <_>6 3 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 2 4 -1.</_>
        <_>7 2 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 6 4 -1.</_>
        <_>8 2 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 11 18 -1.</_>
        <_>6 11 11 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 1 9 -1.</_>
        <_>6 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 6 3 -1.</_>
        <_>8 3 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 8 2 -1.</_>
        <_>6 3 4 1 2.</_>
        <_>10 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 10 10 -1.</_>
        <_>6 3 5 5 2.</_>
        <_>11 8 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 3 -1.</_>
        <_>7 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 7 -1.</_>
        <_>8 4 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 1 -1.</_>
        <_>7 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 2 -1.</_>
        <_>7 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 2 3 -1.</_>
        <_>7 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 3 -1.</_>
        <_>7 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 2 6 -1.</_>
        <_>6 5 1 3 2.</_>
        <_>7 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 2 8 -1.</_>
        <_>6 5 1 4 2.</_>
        <_>7 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 11 -1.</_>
        <_>8 5 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 1 -1.</_>
        <_>9 5 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 3 2 -1.</_>
        <_>7 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 5 -1.</_>
        <_>8 6 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 1 -1.</_>
        <_>9 6 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 2 -1.</_>
        <_>9 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 9 11 -1.</_>
        <_>9 6 3 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 10 6 -1.</_>
        <_>6 6 5 3 2.</_>
        <_>11 9 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 9 6 -1.</_>
        <_>6 9 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 2 6 -1.</_>
        <_>6 7 1 3 2.</_>
        <_>7 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 2 2 -1.</_>
        <_>6 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 4 -1.</_>
        <_>8 7 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 5 -1.</_>
        <_>8 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 2 8 -1.</_>
        <_>6 8 1 4 2.</_>
        <_>7 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 3 -1.</_>
        <_>8 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 11 -1.</_>
        <_>8 8 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 5 8 -1.</_>
        <_>6 12 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 6 -1.</_>
        <_>6 10 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 8 3 -1.</_>
        <_>6 9 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 6 1 -1.</_>
        <_>9 9 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 3 3 -1.</_>
        <_>6 10 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 8 2 -1.</_>
        <_>10 9 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 8 6 -1.</_>
        <_>6 11 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 11 9 -1.</_>
        <_>6 12 11 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 12 10 -1.</_>
        <_>12 10 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 7 8 -1.</_>
        <_>6 14 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 6 3 -1.</_>
        <_>6 12 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 8 6 -1.</_>
        <_>6 14 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 8 9 -1.</_>
        <_>6 14 8 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 9 7 -1.</_>
        <_>9 12 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 6 3 -1.</_>
        <_>6 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 6 2 -1.</_>
        <_>6 13 3 1 2.</_>
        <_>9 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 7 2 -1.</_>
        <_>6 14 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 6 3 -1.</_>
        <_>6 15 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 9 6 -1.</_>
        <_>6 17 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 15 4 3 -1.</_>
        <_>6 16 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 17 6 2 -1.</_>
        <_>6 17 3 1 2.</_>
        <_>9 18 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 2 2 -1.</_>
        <_>7 0 1 1 2.</_>
        <_>8 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 1 -1.</_>
        <_>9 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 5 -1.</_>
        <_>9 0 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 4 -1.</_>
        <_>7 0 3 2 2.</_>
        <_>10 2 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 6 -1.</_>
        <_>7 0 3 3 2.</_>
        <_>10 3 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 9 17 -1.</_>
        <_>10 0 3 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 5 14 -1.</_>
        <_>7 7 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 9 6 -1.</_>
        <_>7 2 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 3 -1.</_>
        <_>8 1 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 2 8 -1.</_>
        <_>7 1 1 4 2.</_>
        <_>8 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 5 -1.</_>
        <_>8 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 6 3 -1.</_>
        <_>9 1 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 4 6 -1.</_>
        <_>7 3 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 8 6 -1.</_>
        <_>7 3 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 3 2 -1.</_>
        <_>8 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 3 4 -1.</_>
        <_>8 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 3 5 -1.</_>
        <_>8 2 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 1 15 -1.</_>
        <_>7 7 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 3 6 -1.</_>
        <_>8 2 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 3 -1.</_>
        <_>9 2 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 4 -1.</_>
        <_>9 2 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 4 8 -1.</_>
        <_>9 2 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 3 4 -1.</_>
        <_>7 4 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 7 6 -1.</_>
        <_>7 5 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 8 6 -1.</_>
        <_>7 4 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 6 -1.</_>
        <_>8 3 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 3 -1.</_>
        <_>9 3 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 6 -1.</_>
        <_>10 3 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 8 4 -1.</_>
        <_>7 5 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 8 15 -1.</_>
        <_>7 8 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 2 2 -1.</_>
        <_>8 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 2 3 -1.</_>
        <_>8 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 2 4 -1.</_>
        <_>8 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 3 4 -1.</_>
        <_>8 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 2 8 -1.</_>
        <_>7 4 1 4 2.</_>
        <_>8 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 1 10 -1.</_>
        <_>7 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 6 1 -1.</_>
        <_>9 4 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 9 15 -1.</_>
        <_>7 9 9 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 13 16 -1.</_>
        <_>7 12 13 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 1 -1.</_>
        <_>8 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 2 4 -1.</_>
        <_>7 5 1 2 2.</_>
        <_>8 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 3 -1.</_>
        <_>8 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 2 6 -1.</_>
        <_>7 5 1 3 2.</_>
        <_>8 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 4 -1.</_>
        <_>8 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 5 -1.</_>
        <_>8 5 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 2 -1.</_>
        <_>7 5 3 1 2.</_>
        <_>10 6 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 8 2 -1.</_>
        <_>7 6 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 8 15 -1.</_>
        <_>7 10 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 3 1 -1.</_>
        <_>8 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 2 2 -1.</_>
        <_>8 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 2 2 -1.</_>
        <_>7 7 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 10 -1.</_>
        <_>9 6 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 3 -1.</_>
        <_>7 7 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 8 3 -1.</_>
        <_>11 6 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 4 -1.</_>
        <_>7 7 1 2 2.</_>
        <_>8 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 6 -1.</_>
        <_>7 7 1 3 2.</_>
        <_>8 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 6 10 -1.</_>
        <_>9 7 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 8 2 -1.</_>
        <_>11 7 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 8 10 -1.</_>
        <_>7 7 4 5 2.</_>
        <_>11 12 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 2 2 -1.</_>
        <_>7 8 1 1 2.</_>
        <_>8 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 2 -1.</_>
        <_>9 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 3 -1.</_>
        <_>9 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 9 7 -1.</_>
        <_>10 8 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 3 -1.</_>
        <_>7 9 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 7 3 -1.</_>
        <_>7 9 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 7 9 -1.</_>
        <_>7 11 7 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 2 2 -1.</_>
        <_>7 9 1 1 2.</_>
        <_>8 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 2 3 -1.</_>
        <_>7 10 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 8 9 -1.</_>
        <_>7 12 8 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 4 -1.</_>
        <_>9 10 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 6 3 -1.</_>
        <_>7 12 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 7 6 -1.</_>
        <_>7 14 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 8 3 -1.</_>
        <_>7 12 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 9 3 -1.</_>
        <_>7 12 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 6 3 -1.</_>
        <_>9 12 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 4 3 -1.</_>
        <_>7 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 5 3 -1.</_>
        <_>7 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 6 3 -1.</_>
        <_>7 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 6 8 -1.</_>
        <_>7 16 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 9 3 -1.</_>
        <_>7 14 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 2 2 -1.</_>
        <_>7 14 1 1 2.</_>
        <_>8 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 6 2 -1.</_>
        <_>7 15 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 8 6 -1.</_>
        <_>7 17 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 6 4 -1.</_>
        <_>7 18 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 17 2 2 -1.</_>
        <_>7 17 1 1 2.</_>
        <_>8 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 3 6 -1.</_>
        <_>9 0 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 12 -1.</_>
        <_>8 0 1 6 2.</_>
        <_>9 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 4 6 -1.</_>
        <_>8 2 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 4 15 -1.</_>
        <_>8 5 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 8 16 -1.</_>
        <_>8 0 4 8 2.</_>
        <_>12 8 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 9 -1.</_>
        <_>8 3 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 16 -1.</_>
        <_>8 8 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 10 9 -1.</_>
        <_>13 0 5 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 8 15 -1.</_>
        <_>8 5 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 4 -1.</_>
        <_>9 1 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 6 -1.</_>
        <_>9 1 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 4 6 -1.</_>
        <_>8 1 2 3 2.</_>
        <_>10 4 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 12 -1.</_>
        <_>8 5 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 8 10 -1.</_>
        <_>8 1 4 5 2.</_>
        <_>12 6 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 2 -1.</_>
        <_>9 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 18 -1.</_>
        <_>8 11 3 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 4 9 -1.</_>
        <_>8 5 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 10 7 -1.</_>
        <_>13 2 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 1 -1.</_>
        <_>9 3 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 2 -1.</_>
        <_>9 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 4 -1.</_>
        <_>8 3 1 2 2.</_>
        <_>9 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 6 -1.</_>
        <_>8 3 1 3 2.</_>
        <_>9 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 5 -1.</_>
        <_>9 3 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 5 -1.</_>
        <_>9 3 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 6 2 -1.</_>
        <_>10 3 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 6 -1.</_>
        <_>8 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 4 6 -1.</_>
        <_>8 5 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 7 4 -1.</_>
        <_>8 5 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 1 -1.</_>
        <_>9 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 1 3 -1.</_>
        <_>8 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 4 -1.</_>
        <_>9 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 2 8 -1.</_>
        <_>8 4 1 4 2.</_>
        <_>9 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 5 -1.</_>
        <_>9 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 6 -1.</_>
        <_>9 4 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 2 12 -1.</_>
        <_>8 4 1 6 2.</_>
        <_>9 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 9 8 -1.</_>
        <_>11 4 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 6 16 -1.</_>
        <_>8 4 3 8 2.</_>
        <_>11 12 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 12 9 -1.</_>
        <_>14 4 6 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 2 -1.</_>
        <_>9 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 3 -1.</_>
        <_>9 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 2 4 -1.</_>
        <_>9 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 4 -1.</_>
        <_>9 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 2 14 -1.</_>
        <_>8 12 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 7 -1.</_>
        <_>10 5 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 14 -1.</_>
        <_>10 5 2 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 3 -1.</_>
        <_>8 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 14 -1.</_>
        <_>8 5 3 7 2.</_>
        <_>11 12 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 5 6 -1.</_>
        <_>8 8 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 2 -1.</_>
        <_>8 6 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 6 -1.</_>
        <_>8 8 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 7 14 -1.</_>
        <_>8 12 7 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 1 3 -1.</_>
        <_>8 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 2 -1.</_>
        <_>9 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 10 -1.</_>
        <_>8 6 2 5 2.</_>
        <_>10 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 7 -1.</_>
        <_>10 6 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 6 13 -1.</_>
        <_>10 6 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 2 -1.</_>
        <_>8 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 6 14 -1.</_>
        <_>8 6 3 7 2.</_>
        <_>11 13 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 8 3 -1.</_>
        <_>12 6 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 12 -1.</_>
        <_>8 13 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 12 12 -1.</_>
        <_>12 7 4 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 10 4 -1.</_>
        <_>13 7 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 12 13 -1.</_>
        <_>14 7 6 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 9 9 -1.</_>
        <_>8 10 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 1 10 -1.</_>
        <_>8 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 4 2 -1.</_>
        <_>8 9 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 1 3 -1.</_>
        <_>8 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 1 6 -1.</_>
        <_>8 11 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 4 -1.</_>
        <_>9 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 1 8 -1.</_>
        <_>8 13 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 3 -1.</_>
        <_>8 10 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 3 -1.</_>
        <_>8 10 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 4 9 -1.</_>
        <_>8 12 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 12 11 -1.</_>
        <_>12 9 4 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 5 3 -1.</_>
        <_>8 11 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 9 9 -1.</_>
        <_>8 13 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 3 -1.</_>
        <_>8 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 5 3 -1.</_>
        <_>8 12 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 7 6 -1.</_>
        <_>8 14 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 4 4 -1.</_>
        <_>10 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 7 2 -1.</_>
        <_>8 13 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 1 2 -1.</_>
        <_>8 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 3 7 -1.</_>
        <_>9 13 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 2 3 -1.</_>
        <_>8 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 2 6 -1.</_>
        <_>8 16 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 5 2 -1.</_>
        <_>8 14 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 2 2 -1.</_>
        <_>8 14 1 1 2.</_>
        <_>9 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 2 3 -1.</_>
        <_>8 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 3 2 -1.</_>
        <_>8 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 2 2 -1.</_>
        <_>8 15 1 1 2.</_>
        <_>9 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 6 5 -1.</_>
        <_>10 15 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 4 2 -1.</_>
        <_>8 17 2 1 2.</_>
        <_>10 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 3 2 -1.</_>
        <_>8 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 2 6 -1.</_>
        <_>9 0 1 3 2.</_>
        <_>10 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 3 6 -1.</_>
        <_>10 0 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 3 15 -1.</_>
        <_>9 5 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 4 -1.</_>
        <_>10 1 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 5 -1.</_>
        <_>10 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 6 -1.</_>
        <_>10 1 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 7 -1.</_>
        <_>10 1 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 8 -1.</_>
        <_>10 1 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 6 1 -1.</_>
        <_>11 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 3 -1.</_>
        <_>9 2 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 15 -1.</_>
        <_>9 6 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 10 7 -1.</_>
        <_>14 1 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 10 12 -1.</_>
        <_>14 1 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 2 -1.</_>
        <_>10 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 3 -1.</_>
        <_>10 2 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 4 -1.</_>
        <_>10 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 9 -1.</_>
        <_>9 5 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 6 13 -1.</_>
        <_>12 2 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 4 6 -1.</_>
        <_>9 4 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 2 -1.</_>
        <_>10 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 3 -1.</_>
        <_>10 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 6 -1.</_>
        <_>9 3 1 3 2.</_>
        <_>10 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 1 16 -1.</_>
        <_>9 11 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 4 3 -1.</_>
        <_>9 4 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 8 12 -1.</_>
        <_>9 3 4 6 2.</_>
        <_>13 9 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 2 2 -1.</_>
        <_>10 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 3 -1.</_>
        <_>10 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 4 -1.</_>
        <_>10 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 2 8 -1.</_>
        <_>9 4 1 4 2.</_>
        <_>10 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 5 10 -1.</_>
        <_>9 9 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 3 2 -1.</_>
        <_>10 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 3 3 -1.</_>
        <_>10 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 2 6 -1.</_>
        <_>9 5 1 3 2.</_>
        <_>10 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 1 14 -1.</_>
        <_>9 12 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 3 8 -1.</_>
        <_>10 5 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 2 12 -1.</_>
        <_>9 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 6 14 -1.</_>
        <_>11 5 2 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 4 15 -1.</_>
        <_>9 10 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 6 8 -1.</_>
        <_>9 9 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 6 15 -1.</_>
        <_>9 10 6 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 10 12 -1.</_>
        <_>9 11 10 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 2 -1.</_>
        <_>10 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 4 -1.</_>
        <_>9 6 1 2 2.</_>
        <_>10 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 6 -1.</_>
        <_>9 6 1 3 2.</_>
        <_>10 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 2 -1.</_>
        <_>9 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 10 -1.</_>
        <_>9 11 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 2 4 -1.</_>
        <_>9 7 1 2 2.</_>
        <_>10 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 1 -1.</_>
        <_>10 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 2 2 -1.</_>
        <_>9 8 1 1 2.</_>
        <_>10 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 1 -1.</_>
        <_>11 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 6 -1.</_>
        <_>9 11 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 4 9 -1.</_>
        <_>9 11 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 2 -1.</_>
        <_>9 9 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 2 -1.</_>
        <_>9 9 1 1 2.</_>
        <_>10 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 6 -1.</_>
        <_>9 12 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 6 -1.</_>
        <_>9 12 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 9 -1.</_>
        <_>9 12 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 8 -1.</_>
        <_>9 13 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 4 1 -1.</_>
        <_>11 10 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 3 6 -1.</_>
        <_>9 13 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 4 -1.</_>
        <_>9 11 1 2 2.</_>
        <_>10 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 3 -1.</_>
        <_>9 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 3 6 -1.</_>
        <_>9 14 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 4 3 -1.</_>
        <_>9 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 6 3 -1.</_>
        <_>9 12 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 1 3 -1.</_>
        <_>9 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 2 -1.</_>
        <_>9 12 1 1 2.</_>
        <_>10 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 3 5 -1.</_>
        <_>10 12 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 3 -1.</_>
        <_>9 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 4 4 -1.</_>
        <_>11 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 3 3 -1.</_>
        <_>9 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 8 3 -1.</_>
        <_>9 13 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 2 -1.</_>
        <_>9 13 1 1 2.</_>
        <_>10 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 3 -1.</_>
        <_>9 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 4 2 -1.</_>
        <_>9 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 4 3 -1.</_>
        <_>9 14 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 5 3 -1.</_>
        <_>9 14 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 10 2 -1.</_>
        <_>9 13 5 1 2.</_>
        <_>14 14 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 1 3 -1.</_>
        <_>9 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 3 6 -1.</_>
        <_>10 14 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 6 2 -1.</_>
        <_>9 14 3 1 2.</_>
        <_>12 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 10 6 -1.</_>
        <_>9 14 5 3 2.</_>
        <_>14 17 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 7 2 -1.</_>
        <_>9 15 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 2 4 -1.</_>
        <_>9 15 1 2 2.</_>
        <_>10 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 2 3 -1.</_>
        <_>9 16 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 6 3 -1.</_>
        <_>9 16 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 2 2 -1.</_>
        <_>9 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 5 4 -1.</_>
        <_>9 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 4 2 -1.</_>
        <_>9 18 2 1 2.</_>
        <_>11 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 6 2 -1.</_>
        <_>9 18 3 1 2.</_>
        <_>12 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 6 -1.</_>
        <_>11 0 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 7 -1.</_>
        <_>11 0 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 6 19 -1.</_>
        <_>13 0 3 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 2 8 -1.</_>
        <_>10 1 1 4 2.</_>
        <_>11 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 4 8 -1.</_>
        <_>10 1 2 4 2.</_>
        <_>12 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 10 16 -1.</_>
        <_>15 1 5 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 2 -1.</_>
        <_>11 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 2 3 -1.</_>
        <_>11 2 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 5 18 -1.</_>
        <_>10 8 5 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 1 3 -1.</_>
        <_>10 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 3 6 -1.</_>
        <_>11 3 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 8 11 -1.</_>
        <_>14 3 4 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 12 -1.</_>
        <_>10 3 5 6 2.</_>
        <_>15 9 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 4 -1.</_>
        <_>11 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 2 8 -1.</_>
        <_>10 4 1 4 2.</_>
        <_>11 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 2 16 -1.</_>
        <_>10 12 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 10 12 -1.</_>
        <_>15 4 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 7 9 -1.</_>
        <_>10 7 7 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 2 -1.</_>
        <_>11 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 2 6 -1.</_>
        <_>10 5 1 3 2.</_>
        <_>11 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 4 -1.</_>
        <_>11 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 6 11 -1.</_>
        <_>12 5 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 8 8 -1.</_>
        <_>14 5 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 5 15 -1.</_>
        <_>10 10 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 3 1 -1.</_>
        <_>11 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 5 6 -1.</_>
        <_>10 8 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 2 -1.</_>
        <_>10 7 1 1 2.</_>
        <_>11 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 3 -1.</_>
        <_>10 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 6 4 -1.</_>
        <_>12 7 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 4 10 -1.</_>
        <_>10 7 2 5 2.</_>
        <_>12 12 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 4 9 -1.</_>
        <_>12 7 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 8 11 -1.</_>
        <_>14 7 4 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 3 1 -1.</_>
        <_>11 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 6 8 -1.</_>
        <_>10 8 3 4 2.</_>
        <_>13 12 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 8 12 -1.</_>
        <_>10 12 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 2 2 -1.</_>
        <_>10 9 1 1 2.</_>
        <_>11 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 3 4 -1.</_>
        <_>11 9 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 6 -1.</_>
        <_>10 13 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 9 -1.</_>
        <_>10 13 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 8 4 -1.</_>
        <_>14 10 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 10 -1.</_>
        <_>10 15 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 10 5 -1.</_>
        <_>15 10 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 4 5 -1.</_>
        <_>12 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 3 3 -1.</_>
        <_>10 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 3 4 -1.</_>
        <_>10 13 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 8 5 -1.</_>
        <_>14 11 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 5 3 -1.</_>
        <_>10 12 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 6 9 -1.</_>
        <_>10 14 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 1 3 -1.</_>
        <_>10 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 2 2 -1.</_>
        <_>10 12 1 1 2.</_>
        <_>11 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 1 8 -1.</_>
        <_>10 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 2 3 -1.</_>
        <_>10 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 4 6 -1.</_>
        <_>10 15 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 1 2 -1.</_>
        <_>10 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 1 3 -1.</_>
        <_>10 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 2 3 -1.</_>
        <_>10 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 6 2 -1.</_>
        <_>10 13 3 1 2.</_>
        <_>13 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 8 2 -1.</_>
        <_>10 13 4 1 2.</_>
        <_>14 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 1 2 -1.</_>
        <_>10 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 1 3 -1.</_>
        <_>10 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 2 2 -1.</_>
        <_>10 14 1 1 2.</_>
        <_>11 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 6 -1.</_>
        <_>11 14 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 2 3 -1.</_>
        <_>10 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 4 2 -1.</_>
        <_>10 14 2 1 2.</_>
        <_>12 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 3 -1.</_>
        <_>10 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 6 2 -1.</_>
        <_>10 14 3 1 2.</_>
        <_>13 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 8 6 -1.</_>
        <_>10 14 4 3 2.</_>
        <_>14 17 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 6 2 -1.</_>
        <_>10 15 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 8 3 -1.</_>
        <_>10 15 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 1 3 -1.</_>
        <_>10 16 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 16 3 4 -1.</_>
        <_>11 16 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 16 2 2 -1.</_>
        <_>10 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 16 4 4 -1.</_>
        <_>10 16 2 2 2.</_>
        <_>12 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 2 10 -1.</_>
        <_>11 0 1 5 2.</_>
        <_>12 5 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 4 16 -1.</_>
        <_>13 0 2 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 16 -1.</_>
        <_>11 0 4 8 2.</_>
        <_>15 8 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 18 -1.</_>
        <_>11 0 4 9 2.</_>
        <_>15 9 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 6 3 -1.</_>
        <_>13 1 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 6 -1.</_>
        <_>11 2 1 3 2.</_>
        <_>12 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 6 2 -1.</_>
        <_>14 2 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 6 13 -1.</_>
        <_>14 2 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 2 -1.</_>
        <_>12 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 2 4 -1.</_>
        <_>11 3 1 2 2.</_>
        <_>12 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 2 6 -1.</_>
        <_>11 3 1 3 2.</_>
        <_>12 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 2 10 -1.</_>
        <_>11 3 1 5 2.</_>
        <_>12 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 1 6 -1.</_>
        <_>11 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 4 14 -1.</_>
        <_>11 4 2 7 2.</_>
        <_>13 11 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 6 8 -1.</_>
        <_>14 4 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 8 8 -1.</_>
        <_>11 4 4 4 2.</_>
        <_>15 8 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 2 4 -1.</_>
        <_>11 5 1 2 2.</_>
        <_>12 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 9 6 -1.</_>
        <_>11 8 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 1 6 -1.</_>
        <_>11 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 3 4 -1.</_>
        <_>12 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 2 6 -1.</_>
        <_>12 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 9 12 -1.</_>
        <_>14 6 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 1 3 -1.</_>
        <_>11 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 5 9 -1.</_>
        <_>11 10 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 7 -1.</_>
        <_>13 8 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 3 -1.</_>
        <_>11 9 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 4 8 -1.</_>
        <_>11 9 2 4 2.</_>
        <_>13 13 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 4 3 -1.</_>
        <_>11 10 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 3 3 -1.</_>
        <_>12 10 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 1 9 -1.</_>
        <_>11 13 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 2 3 -1.</_>
        <_>11 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 7 4 -1.</_>
        <_>11 12 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 1 3 -1.</_>
        <_>11 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 3 2 -1.</_>
        <_>12 11 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 4 8 -1.</_>
        <_>11 15 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 5 9 -1.</_>
        <_>11 14 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 3 3 -1.</_>
        <_>11 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 4 2 -1.</_>
        <_>11 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 1 2 -1.</_>
        <_>11 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 1 3 -1.</_>
        <_>11 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 1 6 -1.</_>
        <_>11 16 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 2 3 -1.</_>
        <_>11 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 6 2 -1.</_>
        <_>11 14 3 1 2.</_>
        <_>14 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 2 2 -1.</_>
        <_>11 15 1 1 2.</_>
        <_>12 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 4 2 -1.</_>
        <_>11 16 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 8 4 -1.</_>
        <_>11 16 4 2 2.</_>
        <_>15 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 3 1 -1.</_>
        <_>13 0 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 6 1 -1.</_>
        <_>15 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 2 12 -1.</_>
        <_>12 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 3 12 -1.</_>
        <_>12 5 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 1 4 -1.</_>
        <_>12 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 1 9 -1.</_>
        <_>12 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 3 15 -1.</_>
        <_>12 10 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 3 4 -1.</_>
        <_>12 9 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 4 9 -1.</_>
        <_>12 11 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 6 1 -1.</_>
        <_>14 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 6 11 -1.</_>
        <_>14 9 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 6 7 -1.</_>
        <_>15 10 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 6 7 -1.</_>
        <_>15 11 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 1 3 -1.</_>
        <_>12 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 1 2 -1.</_>
        <_>12 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 1 3 -1.</_>
        <_>12 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 2 2 -1.</_>
        <_>12 14 1 1 2.</_>
        <_>13 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 2 3 -1.</_>
        <_>12 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 8 6 -1.</_>
        <_>12 14 4 3 2.</_>
        <_>16 17 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 15 1 2 -1.</_>
        <_>12 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 4 14 -1.</_>
        <_>15 1 2 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 2 3 -1.</_>
        <_>14 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 2 9 -1.</_>
        <_>14 8 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 6 10 -1.</_>
        <_>15 9 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 6 10 -1.</_>
        <_>15 10 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 6 9 -1.</_>
        <_>16 11 3 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 2 3 -1.</_>
        <_>13 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 13 1 3 -1.</_>
        <_>13 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 14 2 2 -1.</_>
        <_>13 14 1 1 2.</_>
        <_>14 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 2 16 -1.</_>
        <_>14 8 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 2 6 15 -1.</_>
        <_>14 7 6 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 2 3 -1.</_>
        <_>15 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 3 5 -1.</_>
        <_>15 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 4 4 -1.</_>
        <_>14 4 2 2 2.</_>
        <_>16 6 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 4 3 -1.</_>
        <_>16 4 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 2 3 -1.</_>
        <_>15 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 2 1 -1.</_>
        <_>15 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 2 -1.</_>
        <_>17 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 12 -1.</_>
        <_>14 12 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 3 2 -1.</_>
        <_>14 11 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 3 6 -1.</_>
        <_>14 15 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 6 6 -1.</_>
        <_>14 13 3 3 2.</_>
        <_>17 16 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 17 4 2 -1.</_>
        <_>14 18 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 1 4 -1.</_>
        <_>15 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 3 4 -1.</_>
        <_>16 0 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 3 14 -1.</_>
        <_>16 0 1 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 2 2 -1.</_>
        <_>15 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 3 4 -1.</_>
        <_>16 1 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 2 7 -1.</_>
        <_>16 1 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 2 4 -1.</_>
        <_>16 2 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 4 6 -1.</_>
        <_>17 2 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 2 7 -1.</_>
        <_>16 3 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 4 4 2 -1.</_>
        <_>17 4 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 4 4 -1.</_>
        <_>17 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 2 2 -1.</_>
        <_>16 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 2 4 -1.</_>
        <_>16 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 4 4 -1.</_>
        <_>15 9 2 2 2.</_>
        <_>17 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 5 9 -1.</_>
        <_>15 13 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 2 2 -1.</_>
        <_>15 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 3 2 -1.</_>
        <_>15 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 17 1 2 -1.</_>
        <_>15 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 2 -1.</_>
        <_>16 0 1 1 2.</_>
        <_>17 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 8 -1.</_>
        <_>16 0 1 4 2.</_>
        <_>17 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 12 -1.</_>
        <_>16 4 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 2 4 -1.</_>
        <_>17 1 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 1 6 -1.</_>
        <_>16 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 4 6 -1.</_>
        <_>18 4 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 1 4 -1.</_>
        <_>16 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 2 1 -1.</_>
        <_>17 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 2 2 -1.</_>
        <_>17 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 2 4 -1.</_>
        <_>16 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 4 4 -1.</_>
        <_>16 6 2 2 2.</_>
        <_>18 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 3 6 -1.</_>
        <_>16 11 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 1 4 -1.</_>
        <_>16 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 2 4 -1.</_>
        <_>17 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 2 2 -1.</_>
        <_>17 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 4 2 -1.</_>
        <_>16 10 2 1 2.</_>
        <_>18 11 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 13 1 2 -1.</_>
        <_>16 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 15 4 4 -1.</_>
        <_>16 17 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 19 4 1 -1.</_>
        <_>18 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 1 2 3 -1.</_>
        <_>18 1 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 4 -1.</_>
        <_>17 2 1 2 2.</_>
        <_>18 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 6 -1.</_>
        <_>18 2 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 4 -1.</_>
        <_>17 4 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 3 2 8 -1.</_>
        <_>17 7 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 6 1 6 -1.</_>
        <_>17 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 7 2 8 -1.</_>
        <_>18 7 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 7 2 4 -1.</_>
        <_>17 9 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 1 -1.</_>
        <_>18 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 3 -1.</_>
        <_>18 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 6 -1.</_>
        <_>17 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 9 2 4 -1.</_>
        <_>17 9 1 2 2.</_>
        <_>18 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 13 2 4 -1.</_>
        <_>17 13 1 2 2.</_>
        <_>18 15 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 15 3 1 -1.</_>
        <_>18 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 16 2 2 -1.</_>
        <_>17 16 1 1 2.</_>
        <_>18 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 4 -1.</_>
        <_>19 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 2 11 -1.</_>
        <_>19 1 1 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 4 -1.</_>
        <_>19 2 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 7 -1.</_>
        <_>19 3 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 4 -1.</_>
        <_>18 6 1 2 2.</_>
        <_>19 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 4 -1.</_>
        <_>18 10 1 2 2.</_>
        <_>19 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 19 2 1 -1.</_>
        <_>19 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 0 1 4 -1.</_>
        <_>19 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 8 1 10 -1.</_>
        <_>19 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 10 1 10 -1.</_>
        <_>19 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 16 1 4 -1.</_>
        <_>19 18 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 17 1 2 -1.</_>
        <_>19 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

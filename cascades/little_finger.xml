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
  <stageNum>8</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.632773756980896</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 77 -0.0639769434928894</internalNodes>
          <leafValues>0.6260416507720947 -0.7261724472045898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.011117681860923767</internalNodes>
          <leafValues>-0.5998892188072205 0.500464141368866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.03840629756450653</internalNodes>
          <leafValues>0.5338160395622253 -0.3929722309112549</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.006317414343357086</internalNodes>
          <leafValues>-0.4682233929634094 0.3322347402572632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.001543479971587658</internalNodes>
          <leafValues>0.687981367111206 -0.15249012410640717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.0067203231155872345</internalNodes>
          <leafValues>-0.18124163150787354 0.7106497287750244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.002833212725818157</internalNodes>
          <leafValues>-0.2121380716562271 0.5463943481445312</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.3532794713974</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 13 -0.21362698078155518</internalNodes>
          <leafValues>0.7548187971115112 -0.378920316696167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.024744004011154175</internalNodes>
          <leafValues>0.3464253842830658 -0.7246638536453247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.027492910623550415</internalNodes>
          <leafValues>0.5072806477546692 -0.283819317817688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.003195943310856819</internalNodes>
          <leafValues>0.6842942833900452 -0.1818161904811859</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.0025826040655374527</internalNodes>
          <leafValues>-0.2228964865207672 0.7100161910057068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.002429736778140068</internalNodes>
          <leafValues>0.558397114276886 -0.17369572818279266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.005125168710947037</internalNodes>
          <leafValues>-0.23278029263019562 0.4259582757949829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.002668587490916252</internalNodes>
          <leafValues>0.5535181164741516 -0.2145613729953766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.015970416367053986</internalNodes>
          <leafValues>0.5282063484191895 -0.1386958211660385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.0029276572167873383</internalNodes>
          <leafValues>0.4975750148296356 -0.1922615021467209</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.0254237651824951</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.3307947814464569</internalNodes>
          <leafValues>0.7686628103256226 -0.3435491919517517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.09548531472682953</internalNodes>
          <leafValues>0.47278356552124023 -0.3178776800632477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.0045333318412303925</internalNodes>
          <leafValues>-0.3094480037689209 0.36735519766807556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.0013899020850658417</internalNodes>
          <leafValues>0.5154302716255188 -0.21007303893566132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.004269154742360115</internalNodes>
          <leafValues>0.6894086599349976 -0.18208098411560059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.035469524562358856</internalNodes>
          <leafValues>-0.1806500107049942 0.58674556016922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.010940536856651306</internalNodes>
          <leafValues>0.7043009400367737 -0.1474621742963791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.002305656671524048</internalNodes>
          <leafValues>0.17008553445339203 -0.6293185353279114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0027586426585912704</internalNodes>
          <leafValues>-0.2680912911891937 0.3373202383518219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.0030285725370049477</internalNodes>
          <leafValues>0.607060432434082 -0.1355036497116089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.0059063490480184555</internalNodes>
          <leafValues>-0.15471884608268738 0.621394693851471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.0072097741067409515</internalNodes>
          <leafValues>-0.0773179903626442 0.6461982131004333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.15188848972320557</internalNodes>
          <leafValues>0.45841726660728455 -0.15095116198062897</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.2803990840911865</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 45 0.12658381462097168</internalNodes>
          <leafValues>-0.34458673000335693 0.5472440719604492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.06777118891477585</internalNodes>
          <leafValues>0.5772497057914734 -0.1989438235759735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.004281532019376755</internalNodes>
          <leafValues>-0.15771111845970154 0.7324962019920349</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.005836069583892822</internalNodes>
          <leafValues>0.6146771907806396 -0.21030336618423462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.006460823118686676</internalNodes>
          <leafValues>-0.29485058784484863 0.32214516401290894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.0016980823129415512</internalNodes>
          <leafValues>0.49288344383239746 -0.20994076132774353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.002164013683795929</internalNodes>
          <leafValues>-0.1505536586046219 0.5455332398414612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.01066182553768158</internalNodes>
          <leafValues>-0.6154661178588867 0.19140125811100006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.0031364262104034424</internalNodes>
          <leafValues>0.42461246252059937 -0.24540869891643524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.022994615137577057</internalNodes>
          <leafValues>0.26401636004447937 -0.3439108431339264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.005858764052391052</internalNodes>
          <leafValues>-0.19989711046218872 0.3983656167984009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 -0.0015714559704065323</internalNodes>
          <leafValues>0.5775054693222046 -0.1187250167131424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 0.003810260444879532</internalNodes>
          <leafValues>-0.15025034546852112 0.47954678535461426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.04339780658483505</internalNodes>
          <leafValues>-0.8646723628044128 0.09598983079195023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.03051140159368515</internalNodes>
          <leafValues>0.05829557403922081 -0.8344837427139282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.004675976932048798</internalNodes>
          <leafValues>-0.12544724345207214 0.5692961812019348</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.02261093258857727</internalNodes>
          <leafValues>-0.2675594687461853 0.2684458792209625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.0015439549461007118</internalNodes>
          <leafValues>-0.12068752199411392 0.5507763028144836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.018666744232177734</internalNodes>
          <leafValues>0.22426852583885193 -0.30441972613334656</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.1327804327011108</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 6 -0.4725543260574341</internalNodes>
          <leafValues>0.6778761148452759 -0.24810606241226196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.09485088288784027</internalNodes>
          <leafValues>0.42116495966911316 -0.2446892261505127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.005033703520894051</internalNodes>
          <leafValues>-0.13065285980701447 0.6415661573410034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.006583310663700104</internalNodes>
          <leafValues>0.5487128496170044 -0.1494169980287552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.009471945464611053</internalNodes>
          <leafValues>-0.41486385464668274 0.22729279100894928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.009943932294845581</internalNodes>
          <leafValues>0.19598662853240967 -0.38601580262184143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.003674168139696121</internalNodes>
          <leafValues>-0.15064112842082977 0.6038022041320801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.0018954146653413773</internalNodes>
          <leafValues>-0.18464703857898712 0.43952882289886475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.035057052969932556</internalNodes>
          <leafValues>-0.8612893223762512 0.0813559889793396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.003458866849541664</internalNodes>
          <leafValues>-0.1388314664363861 0.4994755983352661</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.03502810001373291</internalNodes>
          <leafValues>0.0969041958451271 -0.6451512575149536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.004896923899650574</internalNodes>
          <leafValues>-0.1105111613869667 0.5386436581611633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.0058831945061683655</internalNodes>
          <leafValues>-0.11105646938085556 0.5265885591506958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.004630148410797119</internalNodes>
          <leafValues>0.3918936848640442 -0.17531608045101166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.17211131751537323</internalNodes>
          <leafValues>-0.7194425463676453 0.07656334340572357</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.013383209705352783</internalNodes>
          <leafValues>0.14471390843391418 -0.4667549431324005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.003586016595363617</internalNodes>
          <leafValues>0.39387810230255127 -0.14315088093280792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 0.009030342102050781</internalNodes>
          <leafValues>0.14173153042793274 -0.42986002564430237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.027975767850875854</internalNodes>
          <leafValues>-0.1158996969461441 0.4476165175437927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.010394245386123657</internalNodes>
          <leafValues>0.169918030500412 -0.321709543466568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0019437195733189583</internalNodes>
          <leafValues>0.42150604724884033 -0.1385769546031952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.0014819968491792679</internalNodes>
          <leafValues>0.338429719209671 -0.15518155694007874</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.204777479171753</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.05442698299884796</internalNodes>
          <leafValues>0.5049505233764648 -0.3028372824192047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.23201537132263184</internalNodes>
          <leafValues>-0.2024122029542923 0.5136880874633789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.006211340427398682</internalNodes>
          <leafValues>0.554962694644928 -0.13584762811660767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.002278003841638565</internalNodes>
          <leafValues>-0.1510780155658722 0.4518350064754486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.060725778341293335</internalNodes>
          <leafValues>0.15449462831020355 -0.374709814786911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.0654296725988388</internalNodes>
          <leafValues>0.07561327517032623 -0.8782233595848083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.006512157618999481</internalNodes>
          <leafValues>0.48804962635040283 -0.13590995967388153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.002413736656308174</internalNodes>
          <leafValues>-0.12753376364707947 0.6196404695510864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.024392347782850266</internalNodes>
          <leafValues>-0.8090976476669312 0.13006870448589325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.03318434953689575</internalNodes>
          <leafValues>-0.6548268795013428 0.08976554870605469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.0786893218755722</internalNodes>
          <leafValues>0.06145082041621208 -0.7367532253265381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.0218522846698761</internalNodes>
          <leafValues>0.11506141722202301 -0.44715583324432373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.0029268693178892136</internalNodes>
          <leafValues>-0.11384190618991852 0.5671669840812683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.0036389678716659546</internalNodes>
          <leafValues>0.38632476329803467 -0.14936095476150513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.00892416387796402</internalNodes>
          <leafValues>0.3095841705799103 -0.19022059440612793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.0007103942334651947</internalNodes>
          <leafValues>-0.13907621800899506 0.4702196717262268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.003585539758205414</internalNodes>
          <leafValues>-0.1131851077079773 0.3887792229652405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.006666399538516998</internalNodes>
          <leafValues>0.11363954097032547 -0.47193753719329834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 0.007630869746208191</internalNodes>
          <leafValues>-0.18339329957962036 0.3242303133010864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.00898190587759018</internalNodes>
          <leafValues>0.32899153232574463 -0.18064360320568085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.0046995095908641815</internalNodes>
          <leafValues>-0.14440429210662842 0.34384885430336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0033515337854623795</internalNodes>
          <leafValues>0.3795577883720398 -0.13108877837657928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.030411794781684875</internalNodes>
          <leafValues>-0.5920732021331787 0.08253218978643417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.001735625322908163</internalNodes>
          <leafValues>0.602436900138855 -0.09324229508638382</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.146602749824524</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 14 -0.39872026443481445</internalNodes>
          <leafValues>0.5710843205451965 -0.23485228419303894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.06589055061340332</internalNodes>
          <leafValues>0.3146708607673645 -0.33347800374031067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.004303524270653725</internalNodes>
          <leafValues>0.5936794877052307 -0.13409005105495453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.004914168268442154</internalNodes>
          <leafValues>0.503238320350647 -0.17703019082546234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.007017780095338821</internalNodes>
          <leafValues>0.4513506293296814 -0.14595000445842743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.005280349403619766</internalNodes>
          <leafValues>0.11827632039785385 -0.5336650609970093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.003398410975933075</internalNodes>
          <leafValues>-0.2986793518066406 0.19000555574893951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.04014222323894501</internalNodes>
          <leafValues>0.08265834301710129 -0.5856288075447083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.0013439375907182693</internalNodes>
          <leafValues>0.3838110566139221 -0.13169412314891815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.04752040654420853</internalNodes>
          <leafValues>-0.09281184524297714 0.42571955919265747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.004323538392782211</internalNodes>
          <leafValues>-0.10367107391357422 0.38951966166496277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.004054449498653412</internalNodes>
          <leafValues>-0.12306354194879532 0.41095656156539917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.0024718008935451508</internalNodes>
          <leafValues>-0.3837037980556488 0.12522557377815247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.003977973014116287</internalNodes>
          <leafValues>-0.137471541762352 0.3703206479549408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.015123359858989716</internalNodes>
          <leafValues>-0.5592474341392517 0.11512759327888489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0038196947425603867</internalNodes>
          <leafValues>-0.43590572476387024 0.08625585585832596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.004146777093410492</internalNodes>
          <leafValues>0.15697795152664185 -0.31591594219207764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.001443464308977127</internalNodes>
          <leafValues>-0.18177419900894165 0.29299041628837585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.0034964531660079956</internalNodes>
          <leafValues>0.1211833506822586 -0.3719165623188019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.030955776572227478</internalNodes>
          <leafValues>0.25116294622421265 -0.19382208585739136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.061890989542007446</internalNodes>
          <leafValues>-0.0846412405371666 0.7760197520256042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.0014876890927553177</internalNodes>
          <leafValues>0.4237287938594818 -0.11112428456544876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 0.0038790851831436157</internalNodes>
          <leafValues>0.12272721529006958 -0.3950256407260895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 0.013875976204872131</internalNodes>
          <leafValues>-0.1592114418745041 0.2901405990123749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.007328726351261139</internalNodes>
          <leafValues>0.25827133655548096 -0.16441963613033295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.02966412529349327</internalNodes>
          <leafValues>-0.6825850605964661 0.0742407813668251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.12717364728450775</internalNodes>
          <leafValues>0.5073551535606384 -0.09494595974683762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 0.02809765934944153</internalNodes>
          <leafValues>0.0976281464099884 -0.5079201459884644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0030054189264774323</internalNodes>
          <leafValues>0.3055604100227356 -0.13725325465202332</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.180228590965271</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 76 0.1090899258852005</internalNodes>
          <leafValues>-0.3124274015426636 0.5131579041481018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.057192474603652954</internalNodes>
          <leafValues>-0.265429824590683 0.24812732636928558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.005040101706981659</internalNodes>
          <leafValues>0.5778318047523499 -0.10023542493581772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.003376871347427368</internalNodes>
          <leafValues>-0.1719139665365219 0.5163230299949646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.19951578974723816</internalNodes>
          <leafValues>0.39407408237457275 -0.14031638205051422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 0.0017232345417141914</internalNodes>
          <leafValues>-0.15421222150325775 0.43083006143569946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.08057347685098648</internalNodes>
          <leafValues>0.2966199517250061 -0.1445358246564865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.0032147839665412903</internalNodes>
          <leafValues>0.40458279848098755 -0.11555842310190201</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.006076861172914505</internalNodes>
          <leafValues>-0.14461739361286163 0.3312342166900635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.00434720516204834</internalNodes>
          <leafValues>0.1490214765071869 -0.31579214334487915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.010020002722740173</internalNodes>
          <leafValues>0.5967079401016235 -0.09309335798025131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.028688877820968628</internalNodes>
          <leafValues>0.1066596582531929 -0.6847717761993408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.14699730277061462</internalNodes>
          <leafValues>-0.5735774636268616 0.046729523688554764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.003534749150276184</internalNodes>
          <leafValues>-0.3762584626674652 0.11047788709402084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.005201570689678192</internalNodes>
          <leafValues>0.21869200468063354 -0.19619137048721313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.06645207107067108</internalNodes>
          <leafValues>0.054330673068761826 -0.6692553758621216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.006144817918539047</internalNodes>
          <leafValues>-0.12121642380952835 0.32625481486320496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.005032282322645187</internalNodes>
          <leafValues>-0.07727774232625961 0.4609496295452118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.0755060538649559</internalNodes>
          <leafValues>-0.6893548369407654 0.05555885657668114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.02877195179462433</internalNodes>
          <leafValues>-0.14780916273593903 0.2682195007801056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.015391239896416664</internalNodes>
          <leafValues>-0.693034291267395 0.06224288046360016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.0018370449542999268</internalNodes>
          <leafValues>0.3672681748867035 -0.12792456150054932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.014737438410520554</internalNodes>
          <leafValues>0.0770939290523529 -0.6320754885673523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.0015885024331510067</internalNodes>
          <leafValues>0.45650792121887207 -0.09198573231697083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0038020461797714233</internalNodes>
          <leafValues>-0.31212544441223145 0.14103956520557404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.005097493529319763</internalNodes>
          <leafValues>0.08328255265951157 -0.42035192251205444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.010825097560882568</internalNodes>
          <leafValues>-0.0908886045217514 0.4334805905818939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.002189468592405319</internalNodes>
          <leafValues>-0.3117696940898895 0.12022516876459122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.08162567019462585</internalNodes>
          <leafValues>0.048047613352537155 -0.6430270075798035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.09380628168582916</internalNodes>
          <leafValues>-0.6380361914634705 0.05277718976140022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.10053248703479767</internalNodes>
          <leafValues>-0.5321371555328369 0.06286013871431351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.03398880362510681</internalNodes>
          <leafValues>0.20238830149173737 -0.20779411494731903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.006892412900924683</internalNodes>
          <leafValues>0.33560803532600403 -0.11079496890306473</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.002192612737417221</internalNodes>
          <leafValues>-0.11174049228429794 0.3199877440929413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.02273031324148178</internalNodes>
          <leafValues>0.062435321509838104 -0.6471604704856873</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 8 12 -1.</_>
        <_>0 0 4 6 2.</_>
        <_>4 6 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 8 18 -1.</_>
        <_>4 0 4 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 8 8 -1.</_>
        <_>0 1 4 4 2.</_>
        <_>4 5 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 9 14 -1.</_>
        <_>3 6 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 8 10 -1.</_>
        <_>0 11 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 8 -1.</_>
        <_>2 7 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 12 -1.</_>
        <_>6 7 6 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 10 8 -1.</_>
        <_>0 11 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 18 9 -1.</_>
        <_>6 8 6 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 1 -1.</_>
        <_>4 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 4 -1.</_>
        <_>4 0 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 6 10 -1.</_>
        <_>4 6 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 8 4 -1.</_>
        <_>5 6 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 6 -1.</_>
        <_>7 7 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 10 -1.</_>
        <_>7 7 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 15 7 -1.</_>
        <_>6 11 5 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 2 6 -1.</_>
        <_>2 3 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 18 1 -1.</_>
        <_>8 0 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 6 7 -1.</_>
        <_>5 8 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 6 10 -1.</_>
        <_>5 8 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 13 12 -1.</_>
        <_>2 12 13 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 9 8 -1.</_>
        <_>5 10 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 4 2 -1.</_>
        <_>5 0 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 3 9 -1.</_>
        <_>4 6 1 9 3.</_>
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
        <_>3 11 3 5 -1.</_>
        <_>4 11 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 4 12 -1.</_>
        <_>4 6 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 7 10 -1.</_>
        <_>4 5 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 2 15 -1.</_>
        <_>5 1 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 10 8 -1.</_>
        <_>4 6 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 9 10 -1.</_>
        <_>7 3 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 9 10 -1.</_>
        <_>7 5 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 10 12 -1.</_>
        <_>4 6 5 6 2.</_>
        <_>9 12 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 3 7 -1.</_>
        <_>5 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 12 5 -1.</_>
        <_>8 9 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 2 1 -1.</_>
        <_>5 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 8 1 -1.</_>
        <_>8 19 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 5 6 -1.</_>
        <_>5 5 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 10 -1.</_>
        <_>5 12 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 10 10 -1.</_>
        <_>5 12 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 5 12 -1.</_>
        <_>5 14 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 8 -1.</_>
        <_>8 9 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 9 3 -1.</_>
        <_>5 11 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 9 5 -1.</_>
        <_>8 11 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 12 -1.</_>
        <_>6 6 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 12 -1.</_>
        <_>6 0 7 6 2.</_>
        <_>13 6 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 6 -1.</_>
        <_>8 4 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 8 16 -1.</_>
        <_>6 4 4 8 2.</_>
        <_>10 12 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 3 -1.</_>
        <_>6 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 8 -1.</_>
        <_>9 5 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 9 15 -1.</_>
        <_>6 10 9 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 8 -1.</_>
        <_>8 6 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 5 3 -1.</_>
        <_>6 7 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 14 12 -1.</_>
        <_>6 10 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 4 -1.</_>
        <_>7 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 2 -1.</_>
        <_>8 8 2 2 3.</_>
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
        <_>6 8 9 12 -1.</_>
        <_>6 12 9 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 5 3 -1.</_>
        <_>6 11 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 9 6 -1.</_>
        <_>9 11 3 6 3.</_>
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
        <_>7 5 4 9 -1.</_>
        <_>9 5 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 3 6 -1.</_>
        <_>8 6 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 12 -1.</_>
        <_>7 6 3 6 2.</_>
        <_>10 12 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 4 -1.</_>
        <_>8 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 9 3 -1.</_>
        <_>10 8 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 3 1 -1.</_>
        <_>8 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 6 6 -1.</_>
        <_>10 9 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 9 10 -1.</_>
        <_>10 9 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 3 -1.</_>
        <_>8 10 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 8 10 -1.</_>
        <_>7 15 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 3 -1.</_>
        <_>7 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 4 3 -1.</_>
        <_>7 12 4 1 3.</_>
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
        <_>7 12 4 8 -1.</_>
        <_>7 16 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 6 3 -1.</_>
        <_>7 15 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 12 12 -1.</_>
        <_>8 1 6 6 2.</_>
        <_>14 7 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 18 -1.</_>
        <_>8 8 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 3 -1.</_>
        <_>9 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 6 -1.</_>
        <_>8 10 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 7 12 -1.</_>
        <_>8 14 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 2 -1.</_>
        <_>9 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 3 -1.</_>
        <_>9 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 12 4 -1.</_>
        <_>8 11 12 2 2.</_>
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
        <_>8 12 1 3 -1.</_>
        <_>8 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 2 3 -1.</_>
        <_>8 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 7 3 -1.</_>
        <_>8 14 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 3 3 -1.</_>
        <_>8 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 6 2 -1.</_>
        <_>8 14 3 1 2.</_>
        <_>11 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 7 6 -1.</_>
        <_>8 17 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 5 4 -1.</_>
        <_>8 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 9 3 -1.</_>
        <_>12 2 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 6 2 -1.</_>
        <_>11 3 2 2 3.</_>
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
        <_>9 5 8 15 -1.</_>
        <_>9 10 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 10 11 -1.</_>
        <_>14 7 5 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 2 -1.</_>
        <_>10 8 1 2 3.</_>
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
        <_>9 9 3 2 -1.</_>
        <_>10 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 4 8 -1.</_>
        <_>9 13 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 3 1 -1.</_>
        <_>10 10 1 1 3.</_>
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
        <_>9 12 4 3 -1.</_>
        <_>9 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 2 -1.</_>
        <_>9 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 3 3 -1.</_>
        <_>9 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 6 2 -1.</_>
        <_>9 13 3 1 2.</_>
        <_>12 14 3 1 2.</_>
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
        <_>9 14 2 2 -1.</_>
        <_>9 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 4 -1.</_>
        <_>9 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 2 16 -1.</_>
        <_>10 9 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 2 8 -1.</_>
        <_>10 3 1 4 2.</_>
        <_>11 7 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 2 4 -1.</_>
        <_>10 6 1 2 2.</_>
        <_>11 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 1 3 -1.</_>
        <_>10 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 2 3 -1.</_>
        <_>10 12 2 1 3.</_>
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
        <_>10 11 6 5 -1.</_>
        <_>13 11 3 5 2.</_>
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
        <_>10 12 3 3 -1.</_>
        <_>10 13 3 1 3.</_>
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
        <_>10 13 3 3 -1.</_>
        <_>10 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 5 3 -1.</_>
        <_>10 14 5 1 3.</_>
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
        <_>11 1 6 6 -1.</_>
        <_>13 1 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 3 -1.</_>
        <_>12 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 3 4 -1.</_>
        <_>12 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 2 -1.</_>
        <_>13 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 2 3 -1.</_>
        <_>11 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 2 3 -1.</_>
        <_>11 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 1 3 -1.</_>
        <_>11 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 2 3 -1.</_>
        <_>11 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 2 2 -1.</_>
        <_>11 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 4 2 -1.</_>
        <_>11 14 2 1 2.</_>
        <_>13 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 1 2 -1.</_>
        <_>11 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 8 15 -1.</_>
        <_>16 0 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 5 6 -1.</_>
        <_>12 3 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 4 -1.</_>
        <_>12 4 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 2 1 -1.</_>
        <_>13 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 2 3 -1.</_>
        <_>13 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 2 3 -1.</_>
        <_>13 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 15 6 5 -1.</_>
        <_>14 15 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 4 9 -1.</_>
        <_>15 6 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 2 10 -1.</_>
        <_>14 7 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 4 8 -1.</_>
        <_>15 9 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 2 6 -1.</_>
        <_>14 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 19 -1.</_>
        <_>17 0 3 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 12 -1.</_>
        <_>14 6 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 4 6 -1.</_>
        <_>16 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 2 10 -1.</_>
        <_>15 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 4 4 -1.</_>
        <_>16 11 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 6 -1.</_>
        <_>18 8 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 1 8 -1.</_>
        <_>18 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 12 2 8 -1.</_>
        <_>19 12 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

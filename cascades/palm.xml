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
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.1374778747558594</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 250 -0.005365319550037384</internalNodes>
          <leafValues>0.5364806652069092 -0.36660268902778625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.03702305257320404</internalNodes>
          <leafValues>0.45239248871803284 -0.3312585949897766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.010547652840614319</internalNodes>
          <leafValues>0.44873201847076416 -0.20670674741268158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 0.006684120744466782</internalNodes>
          <leafValues>-0.1848732829093933 0.5787391066551208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 -0.003681495785713196</internalNodes>
          <leafValues>0.663204550743103 -0.24043872952461243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 0.006627008318901062</internalNodes>
          <leafValues>-0.05223036929965019 0.6722030639648438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.0058762431144714355</internalNodes>
          <leafValues>0.5422666668891907 -0.14183726906776428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 628 -0.008068636059761047</internalNodes>
          <leafValues>0.5747442245483398 -0.12879784405231476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 624 0.006189111620187759</internalNodes>
          <leafValues>-0.10951888561248779 0.5197837948799133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 -0.01572168618440628</internalNodes>
          <leafValues>-0.7219390273094177 0.08150693774223328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 719 -0.00637652724981308</internalNodes>
          <leafValues>0.39744335412979126 -0.1518571525812149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 740 0.003238813951611519</internalNodes>
          <leafValues>-0.11386898159980774 0.5610606670379639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.002413056790828705</internalNodes>
          <leafValues>0.40823057293891907 -0.12240292876958847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.009259268641471863</internalNodes>
          <leafValues>0.2738964557647705 -0.21612145006656647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 0.025871753692626953</internalNodes>
          <leafValues>-0.1457529217004776 0.5302417874336243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.005804479122161865</internalNodes>
          <leafValues>0.1191612035036087 -0.5561878085136414</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.2065613269805908</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 253 -0.005366053432226181</internalNodes>
          <leafValues>0.5584218502044678 -0.14651493728160858</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 0.0027162842452526093</internalNodes>
          <leafValues>-0.1293967068195343 0.5958008170127869</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 -0.0016691479831933975</internalNodes>
          <leafValues>0.45601293444633484 -0.22829368710517883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 -0.006796073168516159</internalNodes>
          <leafValues>0.6087263822555542 -0.09833379089832306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 0.012069299817085266</internalNodes>
          <leafValues>-0.19266636669635773 0.6065188646316528</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.03756147623062134</internalNodes>
          <leafValues>0.40679800510406494 -0.16154702007770538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.16863086819648743</internalNodes>
          <leafValues>0.494163453578949 -0.16451919078826904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 -0.00893254205584526</internalNodes>
          <leafValues>0.5320345163345337 -0.09764493256807327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 593 0.0018564648926258087</internalNodes>
          <leafValues>-0.19276227056980133 0.33416709303855896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 -0.004397116601467133</internalNodes>
          <leafValues>0.41890859603881836 -0.08145996183156967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 -0.0051884278655052185</internalNodes>
          <leafValues>0.20892548561096191 -0.22195205092430115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 -0.03176739439368248</internalNodes>
          <leafValues>-0.8643358945846558 0.07917918264865875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 -0.055743515491485596</internalNodes>
          <leafValues>-0.8486724495887756 0.046031028032302856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.005509857088327408</internalNodes>
          <leafValues>0.5174767374992371 -0.13045185804367065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.004239657893776894</internalNodes>
          <leafValues>0.5822533965110779 -0.05568861588835716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.03174183890223503</internalNodes>
          <leafValues>-0.6595003008842468 0.07420435547828674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 511 0.07201266288757324</internalNodes>
          <leafValues>-0.19439832866191864 0.23310530185699463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 591 -0.09390626847743988</internalNodes>
          <leafValues>0.5254469513893127 -0.10925860702991486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 0.014477625489234924</internalNodes>
          <leafValues>0.08270806819200516 -0.5807243585586548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.0027090739458799362</internalNodes>
          <leafValues>-0.10441241413354874 0.43737325072288513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.010433487594127655</internalNodes>
          <leafValues>-0.08772227168083191 0.460854172706604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.20651793479919434</internalNodes>
          <leafValues>0.06954371929168701 -0.5742776393890381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 596 0.0012555699795484543</internalNodes>
          <leafValues>-0.1313871443271637 0.2963902950286865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 538 -0.028406832367181778</internalNodes>
          <leafValues>-0.5968684554100037 0.07595805823802948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.0037166178226470947</internalNodes>
          <leafValues>0.08143246173858643 -0.4707227945327759</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 498 -0.0005834945477545261</internalNodes>
          <leafValues>0.2906876504421234 -0.13225442171096802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 705 0.004475167021155357</internalNodes>
          <leafValues>-0.10922223329544067 0.33778414130210876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 0.007431868463754654</internalNodes>
          <leafValues>0.07899460196495056 -0.4788149297237396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.03973907232284546</internalNodes>
          <leafValues>0.21193070709705353 -0.17742718756198883</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.193922758102417</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 57 -0.007183283567428589</internalNodes>
          <leafValues>0.3668723404407501 -0.26212120056152344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 -0.004431342706084251</internalNodes>
          <leafValues>0.5326743721961975 -0.15504080057144165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 -0.00854470208287239</internalNodes>
          <leafValues>0.6626166105270386 -0.1414710432291031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.009106799960136414</internalNodes>
          <leafValues>0.5812919735908508 -0.1634013056755066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.004477076232433319</internalNodes>
          <leafValues>-0.15865787863731384 0.521290123462677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 579 -0.009826000779867172</internalNodes>
          <leafValues>0.5164376497268677 -0.14520767331123352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 -0.004845969378948212</internalNodes>
          <leafValues>0.37999066710472107 -0.13749362528324127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.009354516863822937</internalNodes>
          <leafValues>0.24532170593738556 -0.21767204999923706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.02249962091445923</internalNodes>
          <leafValues>0.2481943815946579 -0.22401948273181915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 659 -0.0018614791333675385</internalNodes>
          <leafValues>0.40630918741226196 -0.14524973928928375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 0.037660740315914154</internalNodes>
          <leafValues>0.07076673209667206 -0.670589804649353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 715 -0.003312841057777405</internalNodes>
          <leafValues>0.3602862060070038 -0.13338802754878998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 -0.01409795880317688</internalNodes>
          <leafValues>-0.7511700987815857 0.05955283343791962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 599 0.01751416176557541</internalNodes>
          <leafValues>0.07803371548652649 -0.4721859097480774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.004942670464515686</internalNodes>
          <leafValues>-0.09594567865133286 0.41078877449035645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.005571313202381134</internalNodes>
          <leafValues>0.5054162740707397 -0.09439422935247421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 -0.004267796874046326</internalNodes>
          <leafValues>0.28948795795440674 -0.15179289877414703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 668 -0.0033671725541353226</internalNodes>
          <leafValues>0.36208662390708923 -0.11837761849164963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 0.0016947761178016663</internalNodes>
          <leafValues>-0.11287828534841537 0.3334420919418335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.053396500647068024</internalNodes>
          <leafValues>-0.6452657580375671 0.06574109196662903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 0.005327645689249039</internalNodes>
          <leafValues>-0.12714934349060059 0.3158838748931885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.05098552256822586</internalNodes>
          <leafValues>0.060809262096881866 -0.8555449843406677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 0.009717300534248352</internalNodes>
          <leafValues>0.08307190239429474 -0.3707100450992584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 -0.01087910681962967</internalNodes>
          <leafValues>-0.48462533950805664 0.06938763707876205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 -0.003448542207479477</internalNodes>
          <leafValues>0.38810715079307556 -0.10537628084421158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.004529628902673721</internalNodes>
          <leafValues>-0.14511001110076904 0.3433580696582794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 0.0451664999127388</internalNodes>
          <leafValues>0.05136387050151825 -0.8201213479042053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 -0.0433318130671978</internalNodes>
          <leafValues>-0.7880379557609558 0.03438125178217888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.0030416492372751236</internalNodes>
          <leafValues>0.4496406614780426 -0.08412494510412216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 0.0020129121840000153</internalNodes>
          <leafValues>0.09591267257928848 -0.36875665187835693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 0.0018659643828868866</internalNodes>
          <leafValues>-0.13383789360523224 0.2705163061618805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.5248037576675415</internalNodes>
          <leafValues>0.8185575008392334 -0.0403943806886673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.008250279352068901</internalNodes>
          <leafValues>0.5738105177879333 -0.053856026381254196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 734 -0.0013829097151756287</internalNodes>
          <leafValues>0.20943740010261536 -0.18435385823249817</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.0653860569000244</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 696 -0.010944552719593048</internalNodes>
          <leafValues>0.5297504663467407 -0.052410900592803955</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 512 0.006522234529256821</internalNodes>
          <leafValues>-0.10117217898368835 0.5217158198356628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 507 -0.010264948010444641</internalNodes>
          <leafValues>0.5732623338699341 -0.16844449937343597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.021373845636844635</internalNodes>
          <leafValues>0.31053483486175537 -0.16808350384235382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.0071662236005067825</internalNodes>
          <leafValues>0.504950761795044 -0.10431894659996033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.03570275753736496</internalNodes>
          <leafValues>-0.7663872241973877 0.05933866277337074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 652 -0.0030102282762527466</internalNodes>
          <leafValues>0.2973181903362274 -0.1688697636127472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 0.028048783540725708</internalNodes>
          <leafValues>-0.17150291800498962 0.22479450702667236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 608 -0.031202197074890137</internalNodes>
          <leafValues>0.29879575967788696 -0.1553410440683365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 717 0.01881331205368042</internalNodes>
          <leafValues>-0.1665671169757843 0.2454511523246765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.009752124547958374</internalNodes>
          <leafValues>0.4880332350730896 -0.08958441019058228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.0016560275107622147</internalNodes>
          <leafValues>0.37628212571144104 -0.12182687968015671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 -0.0033445442095398903</internalNodes>
          <leafValues>0.393537312746048 -0.11918021738529205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.016576718538999557</internalNodes>
          <leafValues>-0.6359831094741821 0.06313535571098328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 564 0.003962390124797821</internalNodes>
          <leafValues>0.07196443527936935 -0.5069682002067566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.07568329572677612</internalNodes>
          <leafValues>0.2502257227897644 -0.13431590795516968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.05145725607872009</internalNodes>
          <leafValues>-0.13450676202774048 0.40197107195854187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 580 -0.00042755529284477234</internalNodes>
          <leafValues>0.1623002290725708 -0.24692939221858978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 588 -0.0034131035208702087</internalNodes>
          <leafValues>0.41778886318206787 -0.08382672816514969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 637 0.004156295210123062</internalNodes>
          <leafValues>-0.09785867482423782 0.36670592427253723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 563 0.015875235199928284</internalNodes>
          <leafValues>-0.15214727818965912 0.2207009196281433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.013602253049612045</internalNodes>
          <leafValues>0.062005527317523956 -0.6359355449676514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 0.01673036813735962</internalNodes>
          <leafValues>0.05781758949160576 -0.5157697200775146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.00533650815486908</internalNodes>
          <leafValues>-0.09404777735471725 0.4146588146686554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 500 0.003337342292070389</internalNodes>
          <leafValues>-0.12819340825080872 0.34000974893569946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.02646448463201523</internalNodes>
          <leafValues>0.04382327198982239 -0.7731117606163025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.0119524747133255</internalNodes>
          <leafValues>0.04621299356222153 -0.5917881727218628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 0.0037003010511398315</internalNodes>
          <leafValues>-0.11641915887594223 0.29668107628822327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 0.00391073152422905</internalNodes>
          <leafValues>-0.12172993272542953 0.32232165336608887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 -0.0074421074241399765</internalNodes>
          <leafValues>-0.6015127301216125 0.06498465687036514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.01392299309372902</internalNodes>
          <leafValues>0.3434462547302246 -0.10308805853128433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 483 0.0014739520847797394</internalNodes>
          <leafValues>0.0906439870595932 -0.411843478679657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.001639828085899353</internalNodes>
          <leafValues>0.20763376355171204 -0.1507119983434677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 -0.003793369047343731</internalNodes>
          <leafValues>0.44382530450820923 -0.06981346756219864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 686 0.0030070971697568893</internalNodes>
          <leafValues>-0.07749340683221817 0.3641754984855652</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.0295102596282959</internalNodes>
          <leafValues>-0.10645107179880142 0.2929326295852661</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.05339626222848892</internalNodes>
          <leafValues>-0.602416455745697 0.05550502985715866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 784 -0.00041082408279180527</internalNodes>
          <leafValues>-0.27243572473526 0.10343574732542038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 737 -0.004046350717544556</internalNodes>
          <leafValues>0.18550871312618256 -0.17238539457321167</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-1.037475347518921</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 -0.5426069498062134</internalNodes>
          <leafValues>0.6269727349281311 -0.0036630036775022745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.01594032347202301</internalNodes>
          <leafValues>-0.0865030586719513 0.6019279360771179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 0.009533032774925232</internalNodes>
          <leafValues>-0.11212294548749924 0.4843786060810089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 589 0.0038592740893363953</internalNodes>
          <leafValues>-0.157076895236969 0.37299132347106934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 0.00677885115146637</internalNodes>
          <leafValues>-0.11855460703372955 0.34175655245780945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.0015235468745231628</internalNodes>
          <leafValues>0.16770733892917633 -0.23263131082057953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.011967256665229797</internalNodes>
          <leafValues>0.2459525465965271 -0.19840507209300995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 0.0042737554758787155</internalNodes>
          <leafValues>-0.09902145713567734 0.38603532314300537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 0.004146469756960869</internalNodes>
          <leafValues>0.0800655260682106 -0.46465185284614563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 673 0.009652793407440186</internalNodes>
          <leafValues>-0.07913916558027267 0.47361910343170166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 716 0.006400004029273987</internalNodes>
          <leafValues>-0.13898761570453644 0.29556193947792053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 0.011521734297275543</internalNodes>
          <leafValues>0.11711151897907257 -0.3705781102180481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 -0.08120992034673691</internalNodes>
          <leafValues>-0.7573211193084717 0.03848201781511307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 -0.007235873490571976</internalNodes>
          <leafValues>-0.36944085359573364 0.08156634867191315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 582 0.004065986722707748</internalNodes>
          <leafValues>-0.11258058995008469 0.291333943605423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 732 0.0018448568880558014</internalNodes>
          <leafValues>0.0761253610253334 -0.4139057397842407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 648 -0.006249222904443741</internalNodes>
          <leafValues>0.3410078287124634 -0.09218433499336243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 -0.0040563419461250305</internalNodes>
          <leafValues>0.3183237910270691 -0.09797092527151108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.00836486741900444</internalNodes>
          <leafValues>0.06217660382390022 -0.5525392889976501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.0033805668354034424</internalNodes>
          <leafValues>0.22451794147491455 -0.1293921023607254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 718 -0.004122044891119003</internalNodes>
          <leafValues>0.3445151448249817 -0.10167434811592102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.008876629173755646</internalNodes>
          <leafValues>0.05324330925941467 -0.7000030279159546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.004975464195013046</internalNodes>
          <leafValues>-0.11785856634378433 0.337117999792099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.001229817047715187</internalNodes>
          <leafValues>-0.3362776041030884 0.0965895801782608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.03508991003036499</internalNodes>
          <leafValues>0.2747398912906647 -0.11524990946054459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 779 -0.002987496554851532</internalNodes>
          <leafValues>-0.20609347522258759 0.15109317004680634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.03409772366285324</internalNodes>
          <leafValues>-0.7005909085273743 0.04094961658120155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 568 0.008889768272638321</internalNodes>
          <leafValues>0.037434760481119156 -0.6501457691192627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.006749697029590607</internalNodes>
          <leafValues>-0.09519856423139572 0.3353356719017029</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.011160049587488174</internalNodes>
          <leafValues>0.32067805528640747 -0.08824105560779572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 0.009985383599996567</internalNodes>
          <leafValues>0.04202539846301079 -0.7794427871704102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 636 0.0055363960564136505</internalNodes>
          <leafValues>-0.10828381031751633 0.3626091778278351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.06603024154901505</internalNodes>
          <leafValues>-0.6376845240592957 0.05491780862212181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 0.0031741857528686523</internalNodes>
          <leafValues>-0.12238215655088425 0.262934148311615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.0009744875133037567</internalNodes>
          <leafValues>-0.12696745991706848 0.24548831582069397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 607 -0.0007966011762619019</internalNodes>
          <leafValues>0.18734228610992432 -0.18140751123428345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.018652867525815964</internalNodes>
          <leafValues>0.038159359246492386 -0.7087432742118835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.001962263137102127</internalNodes>
          <leafValues>0.10282886773347855 -0.27684286236763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 630 -0.008336853235960007</internalNodes>
          <leafValues>0.4882875680923462 -0.06381309032440186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 -0.00903475284576416</internalNodes>
          <leafValues>0.31114158034324646 -0.08402969688177109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 609 -0.003094804473221302</internalNodes>
          <leafValues>-0.7114583849906921 0.04127325490117073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 0.014435440301895142</internalNodes>
          <leafValues>0.04151662066578865 -0.5627620220184326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 0.1392778754234314</internalNodes>
          <leafValues>-0.07847928255796432 0.3400742709636688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.42353296279907227</internalNodes>
          <leafValues>0.541417121887207 -0.050774622708559036</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-0.9840399026870728</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 68 -0.12664589285850525</internalNodes>
          <leafValues>0.4279749393463135 -0.09447236359119415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 -0.008016016334295273</internalNodes>
          <leafValues>0.4014025330543518 -0.1245521605014801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 0.007363744080066681</internalNodes>
          <leafValues>-0.12834230065345764 0.37310880422592163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0056196823716163635</internalNodes>
          <leafValues>0.18451924622058868 -0.21920086443424225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.08227133750915527</internalNodes>
          <leafValues>-0.1417471468448639 0.3480287790298462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 0.007078830152750015</internalNodes>
          <leafValues>-0.07873275876045227 0.43192216753959656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 -0.009870180860161781</internalNodes>
          <leafValues>0.5529996156692505 -0.05008303001523018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.014724569395184517</internalNodes>
          <leafValues>-0.6912192702293396 0.04272840544581413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.004385190084576607</internalNodes>
          <leafValues>0.3162713348865509 -0.0980379730463028</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 0.019617095589637756</internalNodes>
          <leafValues>0.06203462928533554 -0.458812415599823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.07252573221921921</internalNodes>
          <leafValues>-0.8336713314056396 0.0344451479613781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 472 0.003087693825364113</internalNodes>
          <leafValues>0.06991729885339737 -0.45181480050086975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 473 -0.013077620416879654</internalNodes>
          <leafValues>-0.5762641429901123 0.053802017122507095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 -0.008018236607313156</internalNodes>
          <leafValues>0.443684458732605 -0.08071047812700272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.0033372966572642326</internalNodes>
          <leafValues>0.367451012134552 -0.07118307054042816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 0.07001623511314392</internalNodes>
          <leafValues>0.05509746074676514 -0.6584653258323669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 0.017219439148902893</internalNodes>
          <leafValues>0.04767739027738571 -0.4914698302745819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 761 0.0014094728976488113</internalNodes>
          <leafValues>0.09325135499238968 -0.33229151368141174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 -0.004581816494464874</internalNodes>
          <leafValues>0.44834867119789124 -0.07680527865886688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 0.02244165539741516</internalNodes>
          <leafValues>0.041576679795980453 -0.7123933434486389</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 494 0.005849182605743408</internalNodes>
          <leafValues>-0.15341277420520782 0.16836120188236237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 553 0.004896929487586021</internalNodes>
          <leafValues>0.06492725014686584 -0.39706364274024963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 663 0.007841899991035461</internalNodes>
          <leafValues>-0.10324934870004654 0.2748112678527832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 496 0.004659585654735565</internalNodes>
          <leafValues>-0.09178969264030457 0.27803418040275574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 0.00739818811416626</internalNodes>
          <leafValues>-0.08424998819828033 0.3026539087295532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.014907576143741608</internalNodes>
          <leafValues>0.0372123047709465 -0.6802158355712891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 693 0.008436024188995361</internalNodes>
          <leafValues>-0.1034938171505928 0.24710814654827118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 -0.009276341646909714</internalNodes>
          <leafValues>0.2996132969856262 -0.1008043959736824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 645 0.03286314010620117</internalNodes>
          <leafValues>0.08054017275571823 -0.40187960863113403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.0026567503809928894</internalNodes>
          <leafValues>0.2507992684841156 -0.11712037771940231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 613 0.0005055982619524002</internalNodes>
          <leafValues>-0.16961900889873505 0.16560934484004974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.0009082341566681862</internalNodes>
          <leafValues>0.08545004576444626 -0.36426985263824463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 0.04870934784412384</internalNodes>
          <leafValues>0.05117891728878021 -0.5335783958435059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.014112142845988274</internalNodes>
          <leafValues>-0.4613742232322693 0.0521499365568161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.010852605104446411</internalNodes>
          <leafValues>0.18182285130023956 -0.13750505447387695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.002685490995645523</internalNodes>
          <leafValues>-0.08592139929533005 0.309177428483963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.06984247267246246</internalNodes>
          <leafValues>0.032071586698293686 -0.7992186546325684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 529 0.0023870542645454407</internalNodes>
          <leafValues>-0.13290932774543762 0.21085083484649658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 -0.004167959094047546</internalNodes>
          <leafValues>0.29995056986808777 -0.09268646687269211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 -0.028237055987119675</internalNodes>
          <leafValues>-0.7840293049812317 0.03308990225195885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.029024846851825714</internalNodes>
          <leafValues>-0.9485962390899658 0.02016151137650013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.027682214975357056</internalNodes>
          <leafValues>-0.7954780459403992 0.022749297320842743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 -0.024187631905078888</internalNodes>
          <leafValues>0.36824098229408264 -0.07264748215675354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.0019115656614303589</internalNodes>
          <leafValues>-0.09600231796503067 0.3129144608974457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 706 0.0022789016366004944</internalNodes>
          <leafValues>0.08001279830932617 -0.3063019812107086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 592 0.02583460509777069</internalNodes>
          <leafValues>-0.10651129484176636 0.2489817589521408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.001526007428765297</internalNodes>
          <leafValues>-0.29322418570518494 0.08567158132791519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 0.0011376962065696716</internalNodes>
          <leafValues>0.05434061959385872 -0.4128035604953766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 604 0.12181302905082703</internalNodes>
          <leafValues>0.027324317023158073 -0.8004570007324219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 0.0387532040476799</internalNodes>
          <leafValues>-0.07165243476629257 0.38581958413124084</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>59</maxWeakCount>
      <stageThreshold>-1.0783674716949463</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 23 -0.4074660837650299</internalNodes>
          <leafValues>0.5615550875663757 -0.037185125052928925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.004149354994297028</internalNodes>
          <leafValues>0.24576285481452942 -0.17667602002620697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 -0.014156591147184372</internalNodes>
          <leafValues>0.578323245048523 -0.07926283776760101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 0.002682652324438095</internalNodes>
          <leafValues>-0.18812549114227295 0.2623954117298126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 0.0042708925902843475</internalNodes>
          <leafValues>-0.11723760515451431 0.3083827793598175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.009379096329212189</internalNodes>
          <leafValues>0.3845185935497284 -0.09458886831998825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 551 -0.0038164304569363594</internalNodes>
          <leafValues>-0.5962015390396118 0.03966843709349632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 0.0074162110686302185</internalNodes>
          <leafValues>0.09250432997941971 -0.3737868070602417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 0.008792219683527946</internalNodes>
          <leafValues>0.049345485866069794 -0.6079881191253662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 0.008643247187137604</internalNodes>
          <leafValues>-0.10046275705099106 0.3214309811592102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 518 0.009487718343734741</internalNodes>
          <leafValues>0.06683921813964844 -0.5256550908088684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0033715926110744476</internalNodes>
          <leafValues>-0.11259447038173676 0.2525442838668823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.03344924747943878</internalNodes>
          <leafValues>0.06306079775094986 -0.41460147500038147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 0.0005998993292450905</internalNodes>
          <leafValues>0.09756810963153839 -0.3089635670185089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 -0.0010618455708026886</internalNodes>
          <leafValues>0.21961604058742523 -0.1373680680990219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 763 -0.00039275409653782845</internalNodes>
          <leafValues>-0.2615070044994354 0.1087377741932869</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 728 -0.002173282206058502</internalNodes>
          <leafValues>0.4666367173194885 -0.06328913569450378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 557 0.0021567102521657944</internalNodes>
          <leafValues>0.0760769173502922 -0.439881294965744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.00041837897151708603</internalNodes>
          <leafValues>-0.2660292088985443 0.10693252831697464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.01795802265405655</internalNodes>
          <leafValues>-0.08375515788793564 0.3588095009326935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 0.013512946665287018</internalNodes>
          <leafValues>0.04047299548983574 -0.7125880122184753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.003143366426229477</internalNodes>
          <leafValues>0.3575015962123871 -0.08862646669149399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 0.0022706910967826843</internalNodes>
          <leafValues>-0.11069132387638092 0.30574190616607666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 676 0.008336074650287628</internalNodes>
          <leafValues>-0.06654447317123413 0.38735678791999817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 677 0.015919208526611328</internalNodes>
          <leafValues>-0.04742057994008064 0.5773847103118896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.010481491684913635</internalNodes>
          <leafValues>0.0821186825633049 -0.3646838068962097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.0125725157558918</internalNodes>
          <leafValues>0.3864244818687439 -0.062052346765995026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 484 -0.0035513481125235558</internalNodes>
          <leafValues>-0.34065067768096924 0.07426799833774567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 0.01941785216331482</internalNodes>
          <leafValues>0.05415507033467293 -0.4319930374622345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.005232654511928558</internalNodes>
          <leafValues>-0.14227305352687836 0.19219371676445007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 -0.003395901992917061</internalNodes>
          <leafValues>-0.6278762221336365 0.04206680878996849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.00460221990942955</internalNodes>
          <leafValues>0.26868999004364014 -0.09284260869026184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.01878921315073967</internalNodes>
          <leafValues>0.0442332923412323 -0.5336891412734985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 0.014078281819820404</internalNodes>
          <leafValues>-0.07265487313270569 0.39082902669906616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 635 -0.0017531439661979675</internalNodes>
          <leafValues>0.24669627845287323 -0.10312346369028091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.18525183200836182</internalNodes>
          <leafValues>-0.7175506353378296 0.03127423673868179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 0.0015715165063738823</internalNodes>
          <leafValues>0.06123371049761772 -0.38655275106430054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.0009116167202591896</internalNodes>
          <leafValues>-0.3031562864780426 0.07021559774875641</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 0.19471725821495056</internalNodes>
          <leafValues>0.02124466560781002 -0.9730154275894165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 646 -0.011371821165084839</internalNodes>
          <leafValues>-0.37482547760009766 0.06120031327009201</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.014928959310054779</internalNodes>
          <leafValues>0.0545857697725296 -0.399778813123703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 640 0.000888514332473278</internalNodes>
          <leafValues>-0.11631107330322266 0.1968633532524109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.11206411570310593</internalNodes>
          <leafValues>-0.6244474649429321 0.03951558470726013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.002950405701994896</internalNodes>
          <leafValues>-0.0767107829451561 0.32606229186058044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 766 0.004777006804943085</internalNodes>
          <leafValues>0.06570691615343094 -0.35102659463882446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 -0.006360605359077454</internalNodes>
          <leafValues>0.2202710509300232 -0.10720881074666977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.013887669891119003</internalNodes>
          <leafValues>0.04624896124005318 -0.5248221158981323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.004589386284351349</internalNodes>
          <leafValues>0.21966983377933502 -0.11452005803585052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.0022450201213359833</internalNodes>
          <leafValues>0.0669611245393753 -0.3722388744354248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 0.09458079934120178</internalNodes>
          <leafValues>-0.094600610435009 0.24995100498199463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 667 -0.040128692984580994</internalNodes>
          <leafValues>0.29480472207069397 -0.0865849032998085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.04377958923578262</internalNodes>
          <leafValues>-0.03775442764163017 0.5586427450180054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0034411996603012085</internalNodes>
          <leafValues>0.13108839094638824 -0.20669013261795044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 0.00035378849133849144</internalNodes>
          <leafValues>-0.10832323133945465 0.20977985858917236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.05117595195770264</internalNodes>
          <leafValues>0.1479293256998062 -0.16409815847873688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.23833781480789185</internalNodes>
          <leafValues>-0.07182696461677551 0.4089091122150421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 -0.0005844235420227051</internalNodes>
          <leafValues>0.1169905811548233 -0.17975422739982605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 0.0033448636531829834</internalNodes>
          <leafValues>-0.0866006389260292 0.27320313453674316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.014001309871673584</internalNodes>
          <leafValues>0.06324179470539093 -0.405386358499527</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-0.9209717512130737</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 22 -0.19090893864631653</internalNodes>
          <leafValues>0.4486251771450043 -0.09437652677297592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 0.015211239457130432</internalNodes>
          <leafValues>-0.09083058685064316 0.4454610347747803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 -0.015707075595855713</internalNodes>
          <leafValues>0.5703579187393188 -0.06056777387857437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 522 0.00551266223192215</internalNodes>
          <leafValues>-0.18936194479465485 0.3323242664337158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 693 -0.005680166184902191</internalNodes>
          <leafValues>0.22742730379104614 -0.1391218900680542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 0.01807042956352234</internalNodes>
          <leafValues>0.061642806977033615 -0.6874692440032959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 0.0070343464612960815</internalNodes>
          <leafValues>-0.09211844950914383 0.31696388125419617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.006887046620249748</internalNodes>
          <leafValues>0.3780685365200043 -0.09214144945144653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 0.1001904308795929</internalNodes>
          <leafValues>-0.12950187921524048 0.21994273364543915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 495 -0.06205868721008301</internalNodes>
          <leafValues>0.31638121604919434 -0.12167855352163315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.00108285341411829</internalNodes>
          <leafValues>-0.2933320999145508 0.10489122569561005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.015510395169258118</internalNodes>
          <leafValues>0.057910606265068054 -0.6096178889274597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 0.003822688013315201</internalNodes>
          <leafValues>-0.11893260478973389 0.22247684001922607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 597 -0.005238771438598633</internalNodes>
          <leafValues>0.2888554036617279 -0.09447069466114044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.026850491762161255</internalNodes>
          <leafValues>0.03744672238826752 -0.5927827954292297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.06776545941829681</internalNodes>
          <leafValues>0.29140374064445496 -0.09212855994701385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 531 0.006929438561201096</internalNodes>
          <leafValues>0.07586333155632019 -0.3798316717147827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 782 -0.008550431579351425</internalNodes>
          <leafValues>-0.260887086391449 0.10551806539297104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 743 0.0013309717178344727</internalNodes>
          <leafValues>-0.08913188427686691 0.3253612220287323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.017189521342515945</internalNodes>
          <leafValues>0.04909761622548103 -0.6761103868484497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 -0.00867568701505661</internalNodes>
          <leafValues>-0.4372842609882355 0.05486133694648743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.16785943508148193</internalNodes>
          <leafValues>0.026311252266168594 -0.8353785872459412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 762 0.0034636445343494415</internalNodes>
          <leafValues>0.07528392225503922 -0.2807163596153259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 664 -0.005945444107055664</internalNodes>
          <leafValues>0.3683530390262604 -0.06648697704076767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.008012233301997185</internalNodes>
          <leafValues>0.030810223892331123 -0.7204284071922302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 0.0003292746841907501</internalNodes>
          <leafValues>-0.15313534438610077 0.13959598541259766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 727 0.0014933515340089798</internalNodes>
          <leafValues>-0.08574683219194412 0.23708327114582062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.0005169385112822056</internalNodes>
          <leafValues>0.24979713559150696 -0.09575077146291733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 749 -0.0012765787541866302</internalNodes>
          <leafValues>-0.2789449095726013 0.08411939442157745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 0.00544038787484169</internalNodes>
          <leafValues>0.022379709407687187 -0.7500301599502563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 600 -0.002288319170475006</internalNodes>
          <leafValues>0.26612094044685364 -0.08152276277542114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 0.031357940286397934</internalNodes>
          <leafValues>0.030248861759901047 -0.7968180179595947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.0010606730356812477</internalNodes>
          <leafValues>-0.3295777142047882 0.05807507038116455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.0030811745673418045</internalNodes>
          <leafValues>0.3432503938674927 -0.06752099096775055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 773 -0.004395470023155212</internalNodes>
          <leafValues>-0.19621223211288452 0.109456866979599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 662 -0.003500882536172867</internalNodes>
          <leafValues>0.22036197781562805 -0.10574407875537872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 0.013249322772026062</internalNodes>
          <leafValues>0.030763091519474983 -0.7003492712974548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 -0.0006213742308318615</internalNodes>
          <leafValues>0.2311476618051529 -0.09925668686628342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.005377257242798805</internalNodes>
          <leafValues>0.31080392003059387 -0.06740982085466385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 750 0.004627048969268799</internalNodes>
          <leafValues>0.05606973171234131 -0.398152232170105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.006170995533466339</internalNodes>
          <leafValues>-0.12610936164855957 0.17376580834388733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 509 -0.029837893322110176</internalNodes>
          <leafValues>-0.8144672513008118 0.030669057741761208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 0.12015476822853088</internalNodes>
          <leafValues>0.019305456429719925 -0.7890159487724304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 -0.004379685968160629</internalNodes>
          <leafValues>0.2436521053314209 -0.08964981883764267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.028845693916082382</internalNodes>
          <leafValues>-0.4121971130371094 0.05365373194217682</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 535 -0.03346030414104462</internalNodes>
          <leafValues>-0.5980836153030396 0.030641410499811172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 515 0.003240928053855896</internalNodes>
          <leafValues>-0.1063016802072525 0.21119758486747742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 0.011607056483626366</internalNodes>
          <leafValues>0.044134289026260376 -0.5542996525764465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 0.0014485567808151245</internalNodes>
          <leafValues>-0.1108563095331192 0.19456253945827484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 -0.0030629076063632965</internalNodes>
          <leafValues>0.19589237868785858 -0.11131791025400162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.01645101234316826</internalNodes>
          <leafValues>-0.6477817893028259 0.03446364030241966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.002229290083050728</internalNodes>
          <leafValues>0.2495855987071991 -0.10062459111213684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 550 0.002482529729604721</internalNodes>
          <leafValues>0.03413061797618866 -0.6560699939727783</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-0.9871517419815063</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 142 -0.06875115633010864</internalNodes>
          <leafValues>0.5603864789009094 -0.01423624437302351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.026778213679790497</internalNodes>
          <leafValues>0.29748520255088806 -0.1462574303150177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.023263588547706604</internalNodes>
          <leafValues>-0.06398086249828339 0.5695788264274597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 -0.008244780823588371</internalNodes>
          <leafValues>0.4295558035373688 -0.11053285002708435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 620 -0.0015038326382637024</internalNodes>
          <leafValues>-0.26038333773612976 0.10453163087368011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.029024675488471985</internalNodes>
          <leafValues>-0.3741567134857178 0.07184712588787079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 556 -0.0015066349878907204</internalNodes>
          <leafValues>-0.3728604316711426 0.08965729922056198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.04897559434175491</internalNodes>
          <leafValues>-0.5387753844261169 0.035650767385959625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.004469040781259537</internalNodes>
          <leafValues>-0.08478847146034241 0.28439414501190186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.00855221226811409</internalNodes>
          <leafValues>0.3642615079879761 -0.06547324359416962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 -0.006364453583955765</internalNodes>
          <leafValues>-0.5342254042625427 0.04113205894827843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.010182712227106094</internalNodes>
          <leafValues>0.32073479890823364 -0.06997117400169373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.0639474019408226</internalNodes>
          <leafValues>-0.45929956436157227 0.050671856850385666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 690 -0.023477628827095032</internalNodes>
          <leafValues>0.2959224581718445 -0.09015800803899765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.018180374056100845</internalNodes>
          <leafValues>-0.6284193396568298 0.03182012960314751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 769 -0.00045734085142612457</internalNodes>
          <leafValues>-0.2624332308769226 0.09371520578861237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.003496423363685608</internalNodes>
          <leafValues>0.07775038480758667 -0.32474708557128906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 0.0035150982439517975</internalNodes>
          <leafValues>-0.09718887507915497 0.2526707053184509</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.007518112659454346</internalNodes>
          <leafValues>0.27532973885536194 -0.11883479356765747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.0009910734370350838</internalNodes>
          <leafValues>-0.2930804491043091 0.08601804077625275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 -0.10995346307754517</internalNodes>
          <leafValues>0.2667463421821594 -0.09096964448690414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 621 0.16089677810668945</internalNodes>
          <leafValues>-0.08354921638965607 0.30066582560539246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.07225155085325241</internalNodes>
          <leafValues>-0.6185380220413208 0.035756152123212814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.013711180537939072</internalNodes>
          <leafValues>-0.06254120916128159 0.3886070251464844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 0.004113581031560898</internalNodes>
          <leafValues>-0.09008854627609253 0.24276162683963776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 770 0.0012346189469099045</internalNodes>
          <leafValues>0.0771268755197525 -0.28597116470336914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 -0.003348984755575657</internalNodes>
          <leafValues>-0.3509146273136139 0.062169305980205536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 695 0.015197798609733582</internalNodes>
          <leafValues>-0.09698699414730072 0.27730658650398254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 618 0.0006381310522556305</internalNodes>
          <leafValues>-0.1347711682319641 0.16675038635730743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.006716316565871239</internalNodes>
          <leafValues>0.38373616337776184 -0.062481846660375595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 -0.0028571821749210358</internalNodes>
          <leafValues>-0.46885553002357483 0.05654870346188545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 0.0029607824981212616</internalNodes>
          <leafValues>-0.12150132656097412 0.21050798892974854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 651 0.016114886850118637</internalNodes>
          <leafValues>0.035696957260370255 -0.6836305260658264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 698 0.009509563446044922</internalNodes>
          <leafValues>-0.087300144135952 0.27827855944633484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.012937406077980995</internalNodes>
          <leafValues>0.026825524866580963 -0.7050368189811707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.02421507239341736</internalNodes>
          <leafValues>-0.0825495794415474 0.2612910568714142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.018828019499778748</internalNodes>
          <leafValues>-0.334296852350235 0.06978791952133179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.055312857031822205</internalNodes>
          <leafValues>0.2238667607307434 -0.10081397742033005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.013066515326499939</internalNodes>
          <leafValues>-0.5558941960334778 0.04136020690202713</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.004513463005423546</internalNodes>
          <leafValues>0.370566189289093 -0.06094565987586975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.09515783190727234</internalNodes>
          <leafValues>-0.08030293881893158 0.26588231325149536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.003782445564866066</internalNodes>
          <leafValues>0.3048340678215027 -0.08620119094848633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.013082712888717651</internalNodes>
          <leafValues>-0.08349728584289551 0.26694393157958984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.0015315096825361252</internalNodes>
          <leafValues>-0.23147161304950714 0.106043741106987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.09594002366065979</internalNodes>
          <leafValues>0.05151229724287987 -0.3778100311756134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 0.007984578609466553</internalNodes>
          <leafValues>0.028780268505215645 -0.7747532725334167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.017679594457149506</internalNodes>
          <leafValues>-0.08709888905286789 0.2624654471874237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.0008794805034995079</internalNodes>
          <leafValues>-0.07511676102876663 0.2684294283390045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 0.008975323289632797</internalNodes>
          <leafValues>0.02929876185953617 -0.7117583155632019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0011179856956005096</internalNodes>
          <leafValues>-0.11131024360656738 0.19233201444149017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 -0.003416635561734438</internalNodes>
          <leafValues>-0.6207094192504883 0.03338457643985748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0037158243358135223</internalNodes>
          <leafValues>0.07881879806518555 -0.24900037050247192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 0.057439982891082764</internalNodes>
          <leafValues>-0.058077603578567505 0.33664166927337646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 505 -0.0030165472999215126</internalNodes>
          <leafValues>0.2766638696193695 -0.06759268045425415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.0056031495332717896</internalNodes>
          <leafValues>-0.27435848116874695 0.0767609030008316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 432 -0.02724311500787735</internalNodes>
          <leafValues>0.5817620158195496 -0.03944382071495056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.010626114904880524</internalNodes>
          <leafValues>0.035414502024650574 -0.5830281972885132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.023418646305799484</internalNodes>
          <leafValues>0.4468954801559448 -0.05532129108905792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 -0.01107718050479889</internalNodes>
          <leafValues>-0.23463955521583557 0.09225121885538101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.05176694691181183</internalNodes>
          <leafValues>0.03430863469839096 -0.5992162823677063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 644 -0.004430657252669334</internalNodes>
          <leafValues>0.306830495595932 -0.08247027546167374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 -0.004976347088813782</internalNodes>
          <leafValues>0.22133459150791168 -0.09917408972978592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 0.003338780254125595</internalNodes>
          <leafValues>-0.11038102954626083 0.2062338888645172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 -0.0042518675327301025</internalNodes>
          <leafValues>-0.3281328082084656 0.05849708616733551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 0.03449345380067825</internalNodes>
          <leafValues>0.03048991598188877 -0.7211401462554932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 542 -0.02215314283967018</internalNodes>
          <leafValues>-0.33358028531074524 0.05036826431751251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.0037506725639104843</internalNodes>
          <leafValues>-0.06331594288349152 0.34176376461982727</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-0.9546869397163391</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 413 0.023330286145210266</internalNodes>
          <leafValues>-0.13616213202476501 0.3474026024341583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 704 0.003120969980955124</internalNodes>
          <leafValues>-0.09221778064966202 0.43314749002456665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 -0.008111299946904182</internalNodes>
          <leafValues>0.48989129066467285 -0.07385493069887161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 534 0.00695328414440155</internalNodes>
          <leafValues>-0.15862764418125153 0.36427152156829834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.5225298404693604</internalNodes>
          <leafValues>0.5441223978996277 -0.04718624800443649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.02978646755218506</internalNodes>
          <leafValues>0.23936022818088531 -0.15917083621025085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 -0.02355000376701355</internalNodes>
          <leafValues>0.2733355760574341 -0.10798820108175278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.008420247584581375</internalNodes>
          <leafValues>0.4582855701446533 -0.0563838854432106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 0.005699560046195984</internalNodes>
          <leafValues>-0.11499882489442825 0.2563207149505615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 722 0.004944756627082825</internalNodes>
          <leafValues>-0.06434011459350586 0.4100183844566345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 606 0.006601965054869652</internalNodes>
          <leafValues>0.09418171644210815 -0.5252986550331116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 679 -0.004824412055313587</internalNodes>
          <leafValues>0.4785754084587097 -0.08413434028625488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.002299133688211441</internalNodes>
          <leafValues>0.09292984008789062 -0.3323725759983063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 493 0.002300769090652466</internalNodes>
          <leafValues>-0.19533658027648926 0.1402924507856369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.005185779184103012</internalNodes>
          <leafValues>-0.29891055822372437 0.085081085562706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 0.004783205687999725</internalNodes>
          <leafValues>-0.08456027507781982 0.33590373396873474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 730 -0.0005229231901466846</internalNodes>
          <leafValues>-0.27419885993003845 0.09793294966220856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 0.003117825835943222</internalNodes>
          <leafValues>-0.10198748856782913 0.26324915885925293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.07215133309364319</internalNodes>
          <leafValues>-0.7875677943229675 0.03559398278594017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.010003075003623962</internalNodes>
          <leafValues>0.11147571355104446 -0.21841977536678314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 688 -0.002294483594596386</internalNodes>
          <leafValues>0.31107258796691895 -0.08555974811315536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.013175278902053833</internalNodes>
          <leafValues>-0.36921125650405884 0.07018677890300751</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.0013644248247146606</internalNodes>
          <leafValues>-0.224501371383667 0.10450542718172073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 730 0.0004771379753947258</internalNodes>
          <leafValues>0.09856832772493362 -0.2892210781574249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.07716875523328781</internalNodes>
          <leafValues>-0.5711192488670349 0.04064057394862175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 0.0018681231886148453</internalNodes>
          <leafValues>-0.09094531834125519 0.29294103384017944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 0.016463838517665863</internalNodes>
          <leafValues>0.03744881600141525 -0.7171541452407837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.3467947840690613</internalNodes>
          <leafValues>-0.7359570860862732 0.025726402178406715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 -0.008650751784443855</internalNodes>
          <leafValues>-0.6690691113471985 0.029132546856999397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.002983812242746353</internalNodes>
          <leafValues>0.21613581478595734 -0.09909889101982117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 0.029011160135269165</internalNodes>
          <leafValues>0.04547891020774841 -0.5084524750709534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 0.017250072211027145</internalNodes>
          <leafValues>0.02438393607735634 -0.7659101486206055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.005234455689787865</internalNodes>
          <leafValues>0.28543296456336975 -0.08013283461332321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 647 0.0006299447268247604</internalNodes>
          <leafValues>-0.10669607669115067 0.2021639347076416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 -0.023451289162039757</internalNodes>
          <leafValues>-0.9857770204544067 0.022097963839769363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.04753684997558594</internalNodes>
          <leafValues>0.01772289164364338 -0.8549118041992188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 0.006995502859354019</internalNodes>
          <leafValues>-0.0787898600101471 0.298239529132843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 -0.0032826121896505356</internalNodes>
          <leafValues>-0.2735934555530548 0.077177993953228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.03517232835292816</internalNodes>
          <leafValues>-0.07901006937026978 0.25515466928482056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.01967647671699524</internalNodes>
          <leafValues>0.12091636657714844 -0.17565323412418365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 699 0.001736493781208992</internalNodes>
          <leafValues>-0.06380219757556915 0.36939799785614014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.019829019904136658</internalNodes>
          <leafValues>0.4921596944332123 -0.03197222948074341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.04145549610257149</internalNodes>
          <leafValues>-0.8031296730041504 0.029660014435648918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.038282327353954315</internalNodes>
          <leafValues>0.38150444626808167 -0.057417578995227814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.030670905485749245</internalNodes>
          <leafValues>-0.8926661610603333 0.026309603825211525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.006152093410491943</internalNodes>
          <leafValues>-0.07986152917146683 0.28169915080070496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 2.8114765882492065e-05</internalNodes>
          <leafValues>-0.14293085038661957 0.15527048707008362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 588 0.0011885184794664383</internalNodes>
          <leafValues>-0.10881412029266357 0.2020348757505417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 610 0.0028108954429626465</internalNodes>
          <leafValues>0.092257559299469 -0.2831728160381317</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.008694861084222794</internalNodes>
          <leafValues>0.29219239950180054 -0.08846130967140198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 778 -0.00424264557659626</internalNodes>
          <leafValues>-0.406658798456192 0.05008288100361824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 683 -0.0010160598903894424</internalNodes>
          <leafValues>0.18703022599220276 -0.1044234186410904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 692 -0.0017818287014961243</internalNodes>
          <leafValues>0.15561196208000183 -0.11414175480604172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 746 0.00015167752280831337</internalNodes>
          <leafValues>0.09861394762992859 -0.21533671021461487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.0037167146801948547</internalNodes>
          <leafValues>0.2942087650299072 -0.07624275982379913</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 0.001143899280577898</internalNodes>
          <leafValues>0.06645196676254272 -0.30858221650123596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.005979401990771294</internalNodes>
          <leafValues>0.33578944206237793 -0.060140207409858704</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-0.9595374464988708</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 696 -0.026947367936372757</internalNodes>
          <leafValues>0.6376306414604187 0.02138100191950798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.03486928343772888</internalNodes>
          <leafValues>0.3139343857765198 -0.10766103118658066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 0.006117209792137146</internalNodes>
          <leafValues>-0.1371667981147766 0.3139990568161011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 526 -0.0035078516229987144</internalNodes>
          <leafValues>0.4211788773536682 -0.12018819898366928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.0013539120554924011</internalNodes>
          <leafValues>0.12803754210472107 -0.2208012342453003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 696 -0.026947367936372757</internalNodes>
          <leafValues>-0.5736871361732483 0.03360471501946449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 -0.008096115663647652</internalNodes>
          <leafValues>0.38035860657691956 -0.05057899281382561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 0.004983425140380859</internalNodes>
          <leafValues>-0.09730012714862823 0.33517247438430786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 720 -0.012874294072389603</internalNodes>
          <leafValues>0.4217991232872009 -0.06005777418613434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 625 -0.0028717145323753357</internalNodes>
          <leafValues>0.13257022202014923 -0.20972131192684174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 767 -0.0023288223892450333</internalNodes>
          <leafValues>-0.2346944808959961 0.11684533208608627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 -0.012351052835583687</internalNodes>
          <leafValues>-0.6899034976959229 0.030085815116763115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 -0.0003089732490479946</internalNodes>
          <leafValues>-0.2577998638153076 0.12481395155191422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 642 -0.0026913806796073914</internalNodes>
          <leafValues>0.2813083529472351 -0.11383150517940521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.008925303816795349</internalNodes>
          <leafValues>0.079302117228508 -0.3061503469944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 710 -0.0008659381419420242</internalNodes>
          <leafValues>-0.2303653210401535 0.11643382906913757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 0.0017431676387786865</internalNodes>
          <leafValues>-0.13599060475826263 0.20700249075889587</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.006038179621100426</internalNodes>
          <leafValues>0.3756243586540222 -0.052702877670526505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.0032297074794769287</internalNodes>
          <leafValues>-0.12960512936115265 0.20161151885986328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.002939049154520035</internalNodes>
          <leafValues>0.08921817690134048 -0.31024402379989624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.03314599767327309</internalNodes>
          <leafValues>-0.6703978776931763 0.03335929289460182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.001838918775320053</internalNodes>
          <leafValues>-0.28057411313056946 0.0831015408039093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 0.002633368596434593</internalNodes>
          <leafValues>-0.08685312420129776 0.2711396813392639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 0.025470636785030365</internalNodes>
          <leafValues>0.049129705876111984 -0.5769122838973999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 0.0050536394119262695</internalNodes>
          <leafValues>0.04803372547030449 -0.4534982740879059</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.038403481245040894</internalNodes>
          <leafValues>-0.051023878157138824 0.4626905620098114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 468 -0.0018034335225820541</internalNodes>
          <leafValues>0.2390117198228836 -0.09308148175477982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 615 0.0071640536189079285</internalNodes>
          <leafValues>-0.08822005242109299 0.30518507957458496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 678 -0.005905847996473312</internalNodes>
          <leafValues>-0.4048347473144531 0.054596591740846634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 497 -0.002835715189576149</internalNodes>
          <leafValues>0.19558902084827423 -0.12265560030937195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 0.0007730843499302864</internalNodes>
          <leafValues>0.07323434948921204 -0.3150429427623749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 0.0018918830901384354</internalNodes>
          <leafValues>-0.08840514719486237 0.26154395937919617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.003048893064260483</internalNodes>
          <leafValues>-0.09379370510578156 0.2287747859954834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.04366081953048706</internalNodes>
          <leafValues>0.048909034579992294 -0.5070942044258118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 567 -0.002903314307332039</internalNodes>
          <leafValues>-0.28935134410858154 0.06940016150474548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 665 -0.0034805424511432648</internalNodes>
          <leafValues>0.21325497329235077 -0.10852118581533432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 0.008964523673057556</internalNodes>
          <leafValues>0.05853894725441933 -0.3870600759983063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.006959995254874229</internalNodes>
          <leafValues>0.4018217623233795 -0.05820653960108757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.620171070098877</internalNodes>
          <leafValues>0.6206045746803284 -0.02961292676627636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 -0.01245780847966671</internalNodes>
          <leafValues>-0.6843453645706177 0.033684033900499344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.0034029707312583923</internalNodes>
          <leafValues>0.20105312764644623 -0.11085967719554901</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0013579614460468292</internalNodes>
          <leafValues>-0.2760646939277649 0.07306581735610962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.020859330892562866</internalNodes>
          <leafValues>-0.18297632038593292 0.15173721313476562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.0007141157984733582</internalNodes>
          <leafValues>-0.20061558485031128 0.10711020976305008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 721 0.002017212100327015</internalNodes>
          <leafValues>-0.05317031592130661 0.4359022080898285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.0009277341887354851</internalNodes>
          <leafValues>0.09024180471897125 -0.2763253152370453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.07925957441329956</internalNodes>
          <leafValues>-0.05003361403942108 0.4472593367099762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 781 -0.004398483783006668</internalNodes>
          <leafValues>-0.22964812815189362 0.09606783837080002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 670 0.006667140871286392</internalNodes>
          <leafValues>-0.10589376837015152 0.21610504388809204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 623 -0.0008616223931312561</internalNodes>
          <leafValues>0.12049095332622528 -0.17731191217899323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 776 0.0034726783633232117</internalNodes>
          <leafValues>0.07647085934877396 -0.24652071297168732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.013809369876980782</internalNodes>
          <leafValues>0.022874612361192703 -0.8537673354148865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 0.0036248527467250824</internalNodes>
          <leafValues>-0.06325110793113708 0.3714926838874817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 1.2191012501716614e-05</internalNodes>
          <leafValues>-0.15342146158218384 0.1417497843503952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.0006616599857807159</internalNodes>
          <leafValues>0.08745485544204712 -0.22402609884738922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.0029499437659978867</internalNodes>
          <leafValues>-0.23641641438007355 0.09840338677167892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.0017391536384820938</internalNodes>
          <leafValues>-0.09374184161424637 0.2307073473930359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 677 -0.012346623465418816</internalNodes>
          <leafValues>0.43410155177116394 -0.04292558506131172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 736 -0.012418121099472046</internalNodes>
          <leafValues>0.1407461315393448 -0.1517188847064972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 -0.07139626890420914</internalNodes>
          <leafValues>-0.7739523649215698 0.024986037984490395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.0002839788794517517</internalNodes>
          <leafValues>-0.1358489692211151 0.15657824277877808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.0230657160282135</internalNodes>
          <leafValues>0.054922062903642654 -0.3742894232273102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 768 -0.00840357318520546</internalNodes>
          <leafValues>-0.27927741408348083 0.07520567625761032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.003592105582356453</internalNodes>
          <leafValues>0.3589455187320709 -0.0700584426522255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.007321584969758987</internalNodes>
          <leafValues>0.033282142132520676 -0.6229739189147949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.05506211519241333</internalNodes>
          <leafValues>-0.05251683294773102 0.4137805104255676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 586 0.008484970778226852</internalNodes>
          <leafValues>0.05110799893736839 -0.42699190974235535</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-0.9464038014411926</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 47 -0.030004411935806274</internalNodes>
          <leafValues>0.38160470128059387 -0.08342132717370987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 741 -0.013654623180627823</internalNodes>
          <leafValues>0.4878239929676056 -0.07269534468650818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.010528028011322021</internalNodes>
          <leafValues>0.3234251141548157 -0.11740002036094666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 -0.01816609501838684</internalNodes>
          <leafValues>0.5510929226875305 -0.05704662203788757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 -0.010894495993852615</internalNodes>
          <leafValues>0.3819330036640167 -0.05832204595208168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 711 -0.0008731093257665634</internalNodes>
          <leafValues>-0.2958281636238098 0.07322554290294647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 785 0.0005511902272701263</internalNodes>
          <leafValues>0.09815143793821335 -0.2600734829902649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 709 0.001421191729605198</internalNodes>
          <leafValues>0.1076681986451149 -0.2694149315357208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.030027419328689575</internalNodes>
          <leafValues>-0.11752863973379135 0.23656907677650452</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.006335221230983734</internalNodes>
          <leafValues>0.2973634600639343 -0.07482186704874039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 -0.005310475826263428</internalNodes>
          <leafValues>0.3270123600959778 -0.0966150239109993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 0.013069797307252884</internalNodes>
          <leafValues>0.03704706206917763 -0.7149173021316528</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 731 -0.0005836701020598412</internalNodes>
          <leafValues>-0.23769962787628174 0.09935037791728973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 -0.007643787190318108</internalNodes>
          <leafValues>-0.36767998337745667 0.05051744356751442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 602 0.0011969450861215591</internalNodes>
          <leafValues>-0.07555749267339706 0.3579164147377014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 619 -0.027938544750213623</internalNodes>
          <leafValues>0.28588125109672546 -0.0722484141588211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.004231696017086506</internalNodes>
          <leafValues>0.3812433183193207 -0.05624012276530266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.0034533068537712097</internalNodes>
          <leafValues>0.16490614414215088 -0.16657663881778717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 694 -0.011387169361114502</internalNodes>
          <leafValues>0.2727963626384735 -0.08005496114492416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 708 -0.00017291493713855743</internalNodes>
          <leafValues>-0.1943899393081665 0.12477514147758484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0015915622934699059</internalNodes>
          <leafValues>-0.2951093316078186 0.07405982166528702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 723 0.009289126843214035</internalNodes>
          <leafValues>-0.07829466462135315 0.3008926212787628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 0.010687552392482758</internalNodes>
          <leafValues>0.043460022658109665 -0.5721601843833923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.02020411193370819</internalNodes>
          <leafValues>0.06064297631382942 -0.32516971230506897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 0.004111478105187416</internalNodes>
          <leafValues>-0.07536830008029938 0.269476056098938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 674 0.008874749764800072</internalNodes>
          <leafValues>0.058470215648412704 -0.3721065819263458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 617 0.06287002563476562</internalNodes>
          <leafValues>-0.0498102568089962 0.43210849165916443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.004100888967514038</internalNodes>
          <leafValues>0.08988691866397858 -0.2122160941362381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.018501540645956993</internalNodes>
          <leafValues>0.475324422121048 -0.04498598724603653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.003184666857123375</internalNodes>
          <leafValues>-0.3823513686656952 0.058051202446222305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 -0.001230083405971527</internalNodes>
          <leafValues>0.15277859568595886 -0.1322392225265503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.0033575203269720078</internalNodes>
          <leafValues>0.23393133282661438 -0.08628010004758835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 0.006609249860048294</internalNodes>
          <leafValues>-0.07353934645652771 0.2528591752052307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.48415693640708923</internalNodes>
          <leafValues>-0.6717213988304138 0.029905596747994423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.07289749383926392</internalNodes>
          <leafValues>0.22589896619319916 -0.08953122049570084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 543 0.01600569486618042</internalNodes>
          <leafValues>-0.12374214082956314 0.1794838309288025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.01514921709895134</internalNodes>
          <leafValues>-0.059657420963048935 0.3085413873195648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 -0.007408994249999523</internalNodes>
          <leafValues>-0.6589428186416626 0.029683884233236313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 658 -0.01100914180278778</internalNodes>
          <leafValues>0.1974416822195053 -0.09140920639038086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.006797926500439644</internalNodes>
          <leafValues>-0.03282282128930092 0.5022603273391724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 0.003103340044617653</internalNodes>
          <leafValues>0.057315245270729065 -0.3784441649913788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 -0.0009615039452910423</internalNodes>
          <leafValues>0.2597348988056183 -0.0725536197423935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 0.0014343056827783585</internalNodes>
          <leafValues>-0.10272141546010971 0.17565122246742249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 772 -0.003998763859272003</internalNodes>
          <leafValues>-0.2814708352088928 0.07417415082454681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0029769688844680786</internalNodes>
          <leafValues>0.13659313321113586 -0.13331952691078186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 733 -0.001558639109134674</internalNodes>
          <leafValues>0.13088417053222656 -0.14738298952579498</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 742 -0.022076264023780823</internalNodes>
          <leafValues>0.42405322194099426 -0.040899913758039474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 759 -0.0014426596462726593</internalNodes>
          <leafValues>-0.19894221425056458 0.0919947698712349</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.30962762236595154</internalNodes>
          <leafValues>0.018381981179118156 -0.8852057456970215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 594 0.002269664779305458</internalNodes>
          <leafValues>-0.07990303635597229 0.24294419586658478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 0.01480952650308609</internalNodes>
          <leafValues>0.02701406180858612 -0.7185308933258057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.1165725439786911</internalNodes>
          <leafValues>0.019799374043941498 -0.7711837291717529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 0.01298852264881134</internalNodes>
          <leafValues>-0.06626196205615997 0.32585999369621277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 0.002805749885737896</internalNodes>
          <leafValues>0.05681786686182022 -0.4058029055595398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.05637722462415695</internalNodes>
          <leafValues>-0.5552598237991333 0.02827427163720131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 755 -0.0005669142119586468</internalNodes>
          <leafValues>-0.22615782916545868 0.07521389424800873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 644 0.003959333524107933</internalNodes>
          <leafValues>-0.07472442090511322 0.25465127825737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.01579785719513893</internalNodes>
          <leafValues>0.27567359805107117 -0.0677557960152626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 537 0.005776751786470413</internalNodes>
          <leafValues>0.07241357117891312 -0.2465803027153015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.09772390127182007</internalNodes>
          <leafValues>-0.07150965183973312 0.26764705777168274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 777 -0.0007706191390752792</internalNodes>
          <leafValues>-0.29340696334838867 0.06194422021508217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.04085608571767807</internalNodes>
          <leafValues>-0.8585235476493835 0.02045358717441559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 -0.001962786540389061</internalNodes>
          <leafValues>0.20427009463310242 -0.08622853457927704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -3.6043114960193634e-05</internalNodes>
          <leafValues>0.11899647116661072 -0.13931934535503387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 703 0.0025727972388267517</internalNodes>
          <leafValues>-0.03961938992142677 0.42442306876182556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.10553151369094849</internalNodes>
          <leafValues>-0.06954561173915863 0.24180108308792114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 -0.056256022304296494</internalNodes>
          <leafValues>-0.6418161988258362 0.026750830933451653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 0.0014032674953341484</internalNodes>
          <leafValues>-0.06264498084783554 0.29881221055984497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.01714024692773819</internalNodes>
          <leafValues>0.03878286853432655 -0.47508224844932556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.012521058320999146</internalNodes>
          <leafValues>-0.07923011481761932 0.21059437096118927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 0.002396737225353718</internalNodes>
          <leafValues>0.0521068312227726 -0.3828178942203522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 0.0075033605098724365</internalNodes>
          <leafValues>-0.08946353942155838 0.20990537106990814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 0.0037962179630994797</internalNodes>
          <leafValues>0.07056944817304611 -0.3068760633468628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 0.0034483708441257477</internalNodes>
          <leafValues>-0.08965586125850677 0.20062510669231415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.01332046277821064</internalNodes>
          <leafValues>-0.4938216805458069 0.03575407713651657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 624 0.004599995911121368</internalNodes>
          <leafValues>-0.08719199150800705 0.18988172709941864</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-0.8367723822593689</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 154 -0.08566749095916748</internalNodes>
          <leafValues>0.38277238607406616 -0.14575865864753723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.1488453447818756</internalNodes>
          <leafValues>0.3731883466243744 -0.11483090370893478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 -0.021968696266412735</internalNodes>
          <leafValues>0.5007286667823792 -0.05280598625540733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.10123512148857117</internalNodes>
          <leafValues>-0.09734488278627396 0.3901427388191223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 621 0.13059011101722717</internalNodes>
          <leafValues>-0.1275140643119812 0.2705313265323639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 -0.0068780966103076935</internalNodes>
          <leafValues>0.3388790488243103 -0.07114613801240921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 -0.06620602309703827</internalNodes>
          <leafValues>0.3022831678390503 -0.12086517363786697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 638 0.007903102785348892</internalNodes>
          <leafValues>-0.06997757405042648 0.3296549618244171</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 0.00241550849750638</internalNodes>
          <leafValues>0.02909739688038826 -0.6542794704437256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 -0.007504180073738098</internalNodes>
          <leafValues>0.26357242465019226 -0.09301995486021042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 -0.023056015372276306</internalNodes>
          <leafValues>0.2055831402540207 -0.12753009796142578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 622 -0.008365996181964874</internalNodes>
          <leafValues>0.20216220617294312 -0.12184455990791321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 477 -0.0011113015934824944</internalNodes>
          <leafValues>-0.26953405141830444 0.08440346270799637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 510 -0.018164075911045074</internalNodes>
          <leafValues>-0.46995052695274353 0.052055973559617996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 714 0.004225611686706543</internalNodes>
          <leafValues>-0.12792883813381195 0.19969366490840912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 0.012239992618560791</internalNodes>
          <leafValues>0.055333979427814484 -0.4480486512184143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.008205242455005646</internalNodes>
          <leafValues>0.047345224767923355 -0.36518076062202454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 0.00170166976749897</internalNodes>
          <leafValues>-0.10776091367006302 0.23861706256866455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.0026756003499031067</internalNodes>
          <leafValues>-0.0849892646074295 0.2866726517677307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.0015646200627088547</internalNodes>
          <leafValues>-0.3282773196697235 0.07060500234365463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.0015989961102604866</internalNodes>
          <leafValues>0.07042469084262848 -0.35304930806159973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.11145815253257751</internalNodes>
          <leafValues>-0.06840890645980835 0.33053871989250183</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 455 0.0031593311578035355</internalNodes>
          <leafValues>-0.0644916370511055 0.32049843668937683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.011271268129348755</internalNodes>
          <leafValues>0.12840594351291656 -0.1599416881799698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 0.0014173611998558044</internalNodes>
          <leafValues>-0.12248820066452026 0.1828121542930603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 0.006283354014158249</internalNodes>
          <leafValues>-0.07965174317359924 0.2554732859134674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.051755569875240326</internalNodes>
          <leafValues>0.033538468182086945 -0.7049435377120972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 689 -0.004886198788881302</internalNodes>
          <leafValues>0.17104780673980713 -0.1221311166882515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 747 -0.005053965840488672</internalNodes>
          <leafValues>-0.5948302745819092 0.03502913564443588</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 0.012241244316101074</internalNodes>
          <leafValues>0.03004530258476734 -0.579538881778717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.004572812467813492</internalNodes>
          <leafValues>0.2508157789707184 -0.08392815291881561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.003779761493206024</internalNodes>
          <leafValues>-0.10309228301048279 0.24316444993019104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.3475024700164795</internalNodes>
          <leafValues>-0.04367624595761299 0.4676322042942047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 532 -0.05082470178604126</internalNodes>
          <leafValues>0.22504520416259766 -0.09365541487932205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 570 -0.015993408858776093</internalNodes>
          <leafValues>0.2947041690349579 -0.07073427736759186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.06871917843818665</internalNodes>
          <leafValues>0.23740693926811218 -0.09978624433279037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 0.011188790202140808</internalNodes>
          <leafValues>0.04706519469618797 -0.512153685092926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.010420329868793488</internalNodes>
          <leafValues>0.2757490873336792 -0.07170198112726212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.00628403015434742</internalNodes>
          <leafValues>0.49422773718833923 -0.03593861684203148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.007774012163281441</internalNodes>
          <leafValues>-0.3261618912220001 0.06647206842899323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 756 -0.0006687985733151436</internalNodes>
          <leafValues>-0.24006859958171844 0.08278016000986099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 629 -0.002459220588207245</internalNodes>
          <leafValues>0.2615349590778351 -0.07535742968320847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 629 0.002168087288737297</internalNodes>
          <leafValues>-0.0922875702381134 0.2610318064689636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 757 0.0004526660777628422</internalNodes>
          <leafValues>0.07527843117713928 -0.2496008723974228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 -0.014960922300815582</internalNodes>
          <leafValues>-0.3708598017692566 0.05039563775062561</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 0.010299768298864365</internalNodes>
          <leafValues>0.030710257589817047 -0.5638827681541443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.0059177689254283905</internalNodes>
          <leafValues>0.2826310694217682 -0.07361926138401031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.001753922551870346</internalNodes>
          <leafValues>-0.10838226974010468 0.1637151688337326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.06943171471357346</internalNodes>
          <leafValues>-0.5035686492919922 0.04047660902142525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 0.012022342532873154</internalNodes>
          <leafValues>0.038908567279577255 -0.4540466368198395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 565 0.015939775854349136</internalNodes>
          <leafValues>0.020838014781475067 -0.6405240297317505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 627 0.004405682906508446</internalNodes>
          <leafValues>-0.07104397565126419 0.24802951514720917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 598 0.0047422125935554504</internalNodes>
          <leafValues>-0.08782624453306198 0.23530519008636475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 0.00707519706338644</internalNodes>
          <leafValues>0.023816661909222603 -0.8037151098251343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 -0.005963949486613274</internalNodes>
          <leafValues>-0.6539708971977234 0.02223525382578373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.005093693733215332</internalNodes>
          <leafValues>0.18365177512168884 -0.10157795250415802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.0038405247032642365</internalNodes>
          <leafValues>-0.08761773258447647 0.20562823116779327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 669 0.002914123237133026</internalNodes>
          <leafValues>-0.09830374270677567 0.18212983012199402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 650 0.012776851654052734</internalNodes>
          <leafValues>0.02181800827383995 -0.7419365644454956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 547 -0.0006684083491563797</internalNodes>
          <leafValues>0.17990131676197052 -0.1053837239742279</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>72</maxWeakCount>
      <stageThreshold>-0.8684329390525818</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 14 -0.04334217309951782</internalNodes>
          <leafValues>0.2962607741355896 -0.14243102073669434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.004656203091144562</internalNodes>
          <leafValues>-0.30138733983039856 0.1106363981962204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 0.0063996948301792145</internalNodes>
          <leafValues>-0.04372712969779968 0.41654402017593384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.002731757238507271</internalNodes>
          <leafValues>-0.2216954082250595 0.1913881003856659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.07869958877563477</internalNodes>
          <leafValues>0.30964839458465576 -0.07777488231658936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 0.005371075123548508</internalNodes>
          <leafValues>0.02161124348640442 -0.4162583351135254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.004299115389585495</internalNodes>
          <leafValues>0.07041039317846298 -0.2758876383304596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 0.0023134537041187286</internalNodes>
          <leafValues>-0.10309572517871857 0.21754083037376404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 -0.00481080636382103</internalNodes>
          <leafValues>0.2908432185649872 -0.11116574704647064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 748 -0.0008318731561303139</internalNodes>
          <leafValues>-0.29335248470306396 0.10128951817750931</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 499 -0.005339503288269043</internalNodes>
          <leafValues>0.21458923816680908 -0.11597815901041031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 724 0.0012512532994151115</internalNodes>
          <leafValues>-0.06402130424976349 0.3066707253456116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 -0.01028047502040863</internalNodes>
          <leafValues>0.3100200891494751 -0.08541130274534225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 536 0.1506357491016388</internalNodes>
          <leafValues>0.04777858033776283 -0.7624827027320862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.015562336891889572</internalNodes>
          <leafValues>0.037228696048259735 -0.4772419035434723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 0.007136929780244827</internalNodes>
          <leafValues>0.07489383220672607 -0.2948789596557617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 764 -0.001908852718770504</internalNodes>
          <leafValues>-0.2738261818885803 0.0815386176109314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 0.008468031883239746</internalNodes>
          <leafValues>-0.05948224291205406 0.31446748971939087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.020975058898329735</internalNodes>
          <leafValues>-0.5592746734619141 0.03350229933857918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 752 0.004430066794157028</internalNodes>
          <leafValues>0.048309437930583954 -0.39208051562309265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 0.0021432898938655853</internalNodes>
          <leafValues>-0.09595292806625366 0.22926069796085358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.000726696103811264</internalNodes>
          <leafValues>-0.2220722883939743 0.0988149419426918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.0006616348400712013</internalNodes>
          <leafValues>0.07200174778699875 -0.2723456025123596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 655 0.007892854511737823</internalNodes>
          <leafValues>-0.03640739247202873 0.6241790652275085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.011055130511522293</internalNodes>
          <leafValues>-0.27400702238082886 0.07227710634469986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 653 0.014793507754802704</internalNodes>
          <leafValues>0.03126464784145355 -0.5999622941017151</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 0.0058199018239974976</internalNodes>
          <leafValues>-0.09677679091691971 0.19222374260425568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 0.004320051521062851</internalNodes>
          <leafValues>-0.04720744118094444 0.3779350221157074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 490 0.005659796297550201</internalNodes>
          <leafValues>0.05022906884551048 -0.43502601981163025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 546 -0.0074943918734788895</internalNodes>
          <leafValues>-0.40420305728912354 0.04382220283150673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 643 0.01100362092256546</internalNodes>
          <leafValues>-0.06795580685138702 0.27742764353752136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 0.004550054669380188</internalNodes>
          <leafValues>-0.08376526832580566 0.21983487904071808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.1157163605093956</internalNodes>
          <leafValues>-0.4694845378398895 0.03214394673705101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.004472855478525162</internalNodes>
          <leafValues>-0.07273928076028824 0.2577986717224121</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 -0.0021081818267703056</internalNodes>
          <leafValues>-0.5691477060317993 0.03810826316475868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 649 0.016189921647310257</internalNodes>
          <leafValues>0.022191926836967468 -0.6543254256248474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 679 0.007526867091655731</internalNodes>
          <leafValues>-0.03639201819896698 0.590409517288208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.03443758934736252</internalNodes>
          <leafValues>0.028834184631705284 -0.7472919225692749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.016467958688735962</internalNodes>
          <leafValues>0.29923388361930847 -0.06514585018157959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.04491350054740906</internalNodes>
          <leafValues>-0.08158545941114426 0.23981977999210358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 771 -0.0018654689192771912</internalNodes>
          <leafValues>-0.21302483975887299 0.09164028614759445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 712 -0.012842060998082161</internalNodes>
          <leafValues>0.5323041081428528 -0.03749945014715195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 657 0.07012271881103516</internalNodes>
          <leafValues>-0.10205435752868652 0.18707825243473053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 572 -0.008764732629060745</internalNodes>
          <leafValues>0.2954570949077606 -0.07132836431264877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 681 -0.007850676774978638</internalNodes>
          <leafValues>0.2001798301935196 -0.09140335768461227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.02023591846227646</internalNodes>
          <leafValues>0.24219827353954315 -0.07322607189416885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 631 -0.004847018048167229</internalNodes>
          <leafValues>0.27193528413772583 -0.0671304315328598</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 -0.0006359182298183441</internalNodes>
          <leafValues>-0.28082066774368286 0.07277653366327286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 0.013348793610930443</internalNodes>
          <leafValues>0.028522906824946404 -0.6633703112602234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 774 -0.011004611849784851</internalNodes>
          <leafValues>-0.24684907495975494 0.07300548255443573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.0033768415451049805</internalNodes>
          <leafValues>0.12636443972587585 -0.14736299216747284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.05012314021587372</internalNodes>
          <leafValues>-0.8879455924034119 0.02079913020133972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 725 0.009668741375207901</internalNodes>
          <leafValues>-0.0470726303756237 0.45660045742988586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 666 0.0575370192527771</internalNodes>
          <leafValues>0.05440939962863922 -0.35548487305641174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 0.0011406298726797104</internalNodes>
          <leafValues>-0.0641004666686058 0.263822078704834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.017105109989643097</internalNodes>
          <leafValues>-0.05928534269332886 0.3230432868003845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 566 0.04112367331981659</internalNodes>
          <leafValues>0.033315688371658325 -0.5144475102424622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 -0.0032537896186113358</internalNodes>
          <leafValues>-0.32931822538375854 0.04989407956600189</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 605 -0.0007569678127765656</internalNodes>
          <leafValues>0.1421218067407608 -0.14257267117500305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.011811457574367523</internalNodes>
          <leafValues>-0.20710274577140808 0.08550921827554703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.06381282210350037</internalNodes>
          <leafValues>0.1826758235692978 -0.11675804853439331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 0.05869338661432266</internalNodes>
          <leafValues>-0.030614055693149567 0.5944787263870239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 506 0.004029463976621628</internalNodes>
          <leafValues>-0.07312996685504913 0.22585256397724152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 0.0014320863410830498</internalNodes>
          <leafValues>-0.08056412637233734 0.23561273515224457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 0.025216422975063324</internalNodes>
          <leafValues>0.05450672656297684 -0.3220404088497162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.01362314261496067</internalNodes>
          <leafValues>-0.7894412875175476 0.02065647393465042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 660 0.003223491832613945</internalNodes>
          <leafValues>-0.07934911549091339 0.21968068182468414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.01148432120680809</internalNodes>
          <leafValues>0.23849377036094666 -0.07114825397729874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.1741708219051361</internalNodes>
          <leafValues>-0.05005526542663574 0.37916624546051025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.021560225635766983</internalNodes>
          <leafValues>0.04405562952160835 -0.4553352892398834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.008121965453028679</internalNodes>
          <leafValues>0.03885124996304512 -0.4145706295967102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 729 0.0030136816203594208</internalNodes>
          <leafValues>0.06612115353345871 -0.2656574547290802</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>82</maxWeakCount>
      <stageThreshold>-0.8815650939941406</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 44 -0.11800357699394226</internalNodes>
          <leafValues>0.574999988079071 0.021169716492295265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.011439809575676918</internalNodes>
          <leafValues>0.5215893983840942 -0.056461915373802185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 713 0.012696351855993271</internalNodes>
          <leafValues>-0.10968133062124252 0.2957664728164673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.034841008484363556</internalNodes>
          <leafValues>0.23598605394363403 -0.12850411236286163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 528 0.0036142542958259583</internalNodes>
          <leafValues>-0.11790955811738968 0.2538258135318756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 -0.0028219828382134438</internalNodes>
          <leafValues>0.30901122093200684 -0.09383515268564224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.014898158609867096</internalNodes>
          <leafValues>0.31325116753578186 -0.07950625568628311</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.050776414573192596</internalNodes>
          <leafValues>-0.5260075330734253 0.04898015037178993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 707 0.0010362155735492706</internalNodes>
          <leafValues>0.07177986204624176 -0.307159960269928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 0.04334443062543869</internalNodes>
          <leafValues>0.04176345840096474 -0.48878324031829834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.006599477492272854</internalNodes>
          <leafValues>-0.557626485824585 0.04265714809298515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 -0.001541859470307827</internalNodes>
          <leafValues>0.2985396981239319 -0.07190904021263123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.0169886015355587</internalNodes>
          <leafValues>-0.8144378662109375 0.038886453956365585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 541 0.002025870606303215</internalNodes>
          <leafValues>-0.08430514484643936 0.2281203716993332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 -0.05221967399120331</internalNodes>
          <leafValues>-0.40415412187576294 0.04954059422016144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 603 -0.008518420159816742</internalNodes>
          <leafValues>-0.31432321667671204 0.05734102055430412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 0.0012836102396249771</internalNodes>
          <leafValues>-0.0941203385591507 0.22114606201648712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.011294168420135975</internalNodes>
          <leafValues>-0.6077562570571899 0.0386459045112133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 508 0.004481103271245956</internalNodes>
          <leafValues>-0.09655408561229706 0.20302411913871765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 0.004245620220899582</internalNodes>
          <leafValues>-0.08230891823768616 0.24891968071460724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 738 -0.005507633090019226</internalNodes>
          <leafValues>0.11136341094970703 -0.1653655767440796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.005987666547298431</internalNodes>
          <leafValues>0.05812952294945717 -0.3164132237434387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 780 -0.004286337643861771</internalNodes>
          <leafValues>-0.23061668872833252 0.07843264192342758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 577 0.0066227056086063385</internalNodes>
          <leafValues>-0.07626289129257202 0.23484624922275543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 0.01623813807964325</internalNodes>
          <leafValues>-0.04142595827579498 0.4563966989517212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.008878026157617569</internalNodes>
          <leafValues>-0.2993256747722626 0.0691770613193512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 739 0.006252113729715347</internalNodes>
          <leafValues>-0.07515180110931396 0.2544706165790558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0012506209313869476</internalNodes>
          <leafValues>0.12426943331956863 -0.1623973399400711</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.006905561313033104</internalNodes>
          <leafValues>0.3322981595993042 -0.06498395651578903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.011869296431541443</internalNodes>
          <leafValues>0.2549763321876526 -0.07780653983354568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.003970209509134293</internalNodes>
          <leafValues>-0.06469161808490753 0.3342400789260864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 0.003041863441467285</internalNodes>
          <leafValues>0.04684462025761604 -0.4720025658607483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 545 0.03387191891670227</internalNodes>
          <leafValues>-0.09808596223592758 0.17840012907981873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 0.01488165371119976</internalNodes>
          <leafValues>0.029241975396871567 -0.8312552571296692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.0781674012541771</internalNodes>
          <leafValues>-0.5073870420455933 0.024863528087735176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 639 -0.004272717051208019</internalNodes>
          <leafValues>-0.3568136692047119 0.04214366152882576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.05059047043323517</internalNodes>
          <leafValues>-0.3409288823604584 0.04470624402165413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 0.0022115325555205345</internalNodes>
          <leafValues>-0.047155603766441345 0.4079953134059906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.04394218325614929</internalNodes>
          <leafValues>0.0569719523191452 -0.3311387300491333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 634 -0.016101427376270294</internalNodes>
          <leafValues>-0.2542389929294586 0.061241623014211655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 0.0032377727329730988</internalNodes>
          <leafValues>-0.09756612032651901 0.17204254865646362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.03530888631939888</internalNodes>
          <leafValues>-0.5988437533378601 0.0310637429356575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 783 -0.0023352960124611855</internalNodes>
          <leafValues>-0.2767859101295471 0.057048410177230835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.008574765175580978</internalNodes>
          <leafValues>0.03578193113207817 -0.45519208908081055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 0.13460104167461395</internalNodes>
          <leafValues>0.03852987661957741 -0.44836875796318054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 571 0.006296712905168533</internalNodes>
          <leafValues>-0.02857569232583046 0.6067445278167725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 749 -0.0012430446222424507</internalNodes>
          <leafValues>-0.2673255503177643 0.07215738296508789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.0028821323066949844</internalNodes>
          <leafValues>-0.06086011603474617 0.2830556333065033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.01682865247130394</internalNodes>
          <leafValues>0.022832883521914482 -0.7054146528244019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.0017301961779594421</internalNodes>
          <leafValues>0.1325071007013321 -0.11986365169286728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 656 0.06637012958526611</internalNodes>
          <leafValues>0.018672406673431396 -0.8460493087768555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 633 -0.12271583080291748</internalNodes>
          <leafValues>0.8555951714515686 -0.022036049515008926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 559 0.003154221922159195</internalNodes>
          <leafValues>0.06634128838777542 -0.25238266587257385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 0.0015058070421218872</internalNodes>
          <leafValues>-0.0809902623295784 0.21433484554290771</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 -0.011389844119548798</internalNodes>
          <leafValues>-0.40956661105155945 0.041375696659088135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.023247424513101578</internalNodes>
          <leafValues>0.3662109076976776 -0.046824220567941666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 601 -0.018968328833580017</internalNodes>
          <leafValues>-0.35489094257354736 0.05345788970589638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 661 0.005037346854805946</internalNodes>
          <leafValues>-0.04422272369265556 0.3708815574645996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 -0.007682079449295998</internalNodes>
          <leafValues>-0.26709678769111633 0.06793835014104843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 503 -0.00404760055243969</internalNodes>
          <leafValues>-0.22997181117534637 0.06921890377998352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 474 -0.0007799416780471802</internalNodes>
          <leafValues>0.12737999856472015 -0.14953313767910004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 0.032518420368433</internalNodes>
          <leafValues>0.030649006366729736 -0.5086337924003601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 0.007779533043503761</internalNodes>
          <leafValues>0.03482675552368164 -0.4212515652179718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 682 -0.002720372751355171</internalNodes>
          <leafValues>0.521245539188385 -0.034646835178136826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.003422122448682785</internalNodes>
          <leafValues>0.19954659044742584 -0.07816625386476517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.16521573066711426</internalNodes>
          <leafValues>0.3950270712375641 -0.046306729316711426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 617 0.011971056461334229</internalNodes>
          <leafValues>-0.0981617420911789 0.16453902423381805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 0.029030755162239075</internalNodes>
          <leafValues>-0.07176730036735535 0.24948114156723022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.09050285816192627</internalNodes>
          <leafValues>-0.10290650278329849 0.1521221101284027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.029054999351501465</internalNodes>
          <leafValues>0.23600752651691437 -0.08882427960634232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 554 -0.0008320547640323639</internalNodes>
          <leafValues>0.13687361776828766 -0.1238619014620781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 576 0.0030910801142454147</internalNodes>
          <leafValues>-0.06486479192972183 0.24934498965740204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.008184431120753288</internalNodes>
          <leafValues>0.029748568311333656 -0.5547301173210144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.0024958252906799316</internalNodes>
          <leafValues>0.12189517915248871 -0.13581542670726776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 687 -0.03222305327653885</internalNodes>
          <leafValues>0.32147017121315 -0.057626452296972275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.002263077534735203</internalNodes>
          <leafValues>0.2309497743844986 -0.07295063883066177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0033000968396663666</internalNodes>
          <leafValues>-0.0782773420214653 0.25240784883499146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 555 0.02599167823791504</internalNodes>
          <leafValues>0.04527002573013306 -0.443256676197052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 0.15671011805534363</internalNodes>
          <leafValues>-0.039143845438957214 0.43836140632629395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.10677599906921387</internalNodes>
          <leafValues>0.6961876749992371 -0.01998896710574627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -0.08390548825263977</internalNodes>
          <leafValues>0.26757049560546875 -0.062039993703365326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 735 0.030508622527122498</internalNodes>
          <leafValues>-0.060061264783144 0.27545973658561707</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>82</maxWeakCount>
      <stageThreshold>-0.8861794471740723</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 700 0.011198870837688446</internalNodes>
          <leafValues>0.01926572248339653 0.5532544255256653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.006228581070899963</internalNodes>
          <leafValues>0.2611998915672302 -0.15363384783267975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.007028244435787201</internalNodes>
          <leafValues>-0.10824521631002426 0.32567015290260315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 0.01799684762954712</internalNodes>
          <leafValues>-0.023093311116099358 0.4738287031650543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 -0.009919002652168274</internalNodes>
          <leafValues>0.3204040825366974 -0.07515963912010193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.0033437106758356094</internalNodes>
          <leafValues>0.05577847361564636 -0.37128186225891113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.006329996511340141</internalNodes>
          <leafValues>-0.4766712784767151 0.06881482899188995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.002042875625193119</internalNodes>
          <leafValues>-0.2885093092918396 0.05329911410808563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.001219908706843853</internalNodes>
          <leafValues>-0.2298004925251007 0.08036623150110245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 0.0018039382994174957</internalNodes>
          <leafValues>-0.11631233990192413 0.1639508157968521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.14842921495437622</internalNodes>
          <leafValues>0.32744765281677246 -0.04848317429423332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 583 -0.0032853465527296066</internalNodes>
          <leafValues>0.22103005647659302 -0.07729655504226685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 585 0.0021520256996154785</internalNodes>
          <leafValues>-0.11563689261674881 0.17490531504154205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 -0.027148354798555374</internalNodes>
          <leafValues>0.3069630563259125 -0.05186912417411804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.006414841860532761</internalNodes>
          <leafValues>-0.07135628163814545 0.24136203527450562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 684 -0.0010606423020362854</internalNodes>
          <leafValues>-0.22235876321792603 0.08154385536909103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.05154623091220856</internalNodes>
          <leafValues>0.02665264904499054 -0.6211081743240356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 0.011686351150274277</internalNodes>
          <leafValues>0.06264358013868332 -0.2736239433288574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 0.019507918506860733</internalNodes>
          <leafValues>0.034282516688108444 -0.5043570399284363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.00593340490013361</internalNodes>
          <leafValues>0.4399282932281494 -0.042306236922740936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 630 0.0028000585734844208</internalNodes>
          <leafValues>-0.08824114501476288 0.2009963095188141</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 524 0.0032566413283348083</internalNodes>
          <leafValues>0.03478759154677391 -0.48433253169059753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 516 0.0052340030670166016</internalNodes>
          <leafValues>-0.09409411251544952 0.19116100668907166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 -0.0015736529603600502</internalNodes>
          <leafValues>-0.2766341269016266 0.05582539364695549</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.46474313735961914</internalNodes>
          <leafValues>0.018208391964435577 -0.7995098233222961</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.00027240999042987823</internalNodes>
          <leafValues>-0.13071656227111816 0.12770012021064758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.027505382895469666</internalNodes>
          <leafValues>0.21306206285953522 -0.07890450209379196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 0.009136434644460678</internalNodes>
          <leafValues>0.05144306644797325 -0.3571252226829529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.01598796248435974</internalNodes>
          <leafValues>-0.5216231346130371 0.030573667958378792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 -0.024137118831276894</internalNodes>
          <leafValues>-0.473842978477478 0.029442008584737778</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.019314752891659737</internalNodes>
          <leafValues>-0.6393101215362549 0.02084268629550934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 753 -0.0026389434933662415</internalNodes>
          <leafValues>0.18490532040596008 -0.08818171918392181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 0.007888834923505783</internalNodes>
          <leafValues>-0.06183168292045593 0.2508999705314636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 0.003307310864329338</internalNodes>
          <leafValues>0.03757968172430992 -0.42728444933891296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.0053309425711631775</internalNodes>
          <leafValues>-0.07257852703332901 0.26022347807884216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 0.0012770313769578934</internalNodes>
          <leafValues>-0.06383909285068512 0.24694940447807312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.028515266254544258</internalNodes>
          <leafValues>-0.46762290596961975 0.035005394369363785</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.019384942948818207</internalNodes>
          <leafValues>-0.7479798197746277 0.02000591717660427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 775 -0.004731260240077972</internalNodes>
          <leafValues>-0.18815258145332336 0.08118440955877304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.0012545622885227203</internalNodes>
          <leafValues>0.07461521774530411 -0.24304667115211487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 760 -0.06061328202486038</internalNodes>
          <leafValues>0.39821314811706543 -0.04213162511587143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.02300257608294487</internalNodes>
          <leafValues>0.354092001914978 -0.0458696149289608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.00623011589050293</internalNodes>
          <leafValues>0.1374438852071762 -0.12604789435863495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 702 0.008458003401756287</internalNodes>
          <leafValues>-0.029065348207950592 0.5703233480453491</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 561 -0.019012033939361572</internalNodes>
          <leafValues>-0.6781343817710876 0.025011980906128883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.002331581898033619</internalNodes>
          <leafValues>-0.2671132981777191 0.05218665301799774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.02494184672832489</internalNodes>
          <leafValues>-0.07200034707784653 0.21294167637825012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 680 -0.00887974351644516</internalNodes>
          <leafValues>0.16066040098667145 -0.09700437635183334</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 701 0.001147773116827011</internalNodes>
          <leafValues>-0.05925767868757248 0.2361792027950287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 691 -0.004834722727537155</internalNodes>
          <leafValues>0.1767324060201645 -0.09299107640981674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 779 0.0028941407799720764</internalNodes>
          <leafValues>0.10029062628746033 -0.1614755094051361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 539 0.03606659173965454</internalNodes>
          <leafValues>-0.08913325518369675 0.21023757755756378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.008039653301239014</internalNodes>
          <leafValues>-0.0999225378036499 0.16352105140686035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.032990649342536926</internalNodes>
          <leafValues>0.22112800180912018 -0.07722821831703186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 -0.10185091197490692</internalNodes>
          <leafValues>-0.39061439037323 0.042114824056625366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 754 0.005109695717692375</internalNodes>
          <leafValues>0.053052227944135666 -0.32130444049835205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.038283392786979675</internalNodes>
          <leafValues>-0.8924245834350586 0.01825210638344288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.18808694183826447</internalNodes>
          <leafValues>-0.8168354630470276 0.01451102364808321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.004560843110084534</internalNodes>
          <leafValues>0.23712246119976044 -0.08237560093402863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.010082632303237915</internalNodes>
          <leafValues>-0.08037596195936203 0.21317468583583832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.03749153017997742</internalNodes>
          <leafValues>0.03606308996677399 -0.563529908657074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.0032214131206274033</internalNodes>
          <leafValues>-0.2749355733394623 0.05639037862420082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 612 -0.006531320512294769</internalNodes>
          <leafValues>-0.3715573847293854 0.043337445706129074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 745 -0.01009625755250454</internalNodes>
          <leafValues>-0.5843382477760315 0.02922685444355011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 -0.016704948619008064</internalNodes>
          <leafValues>-0.6864485144615173 0.01964128203690052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.0025425925850868225</internalNodes>
          <leafValues>-0.08383505046367645 0.18864144384860992</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 0.027343712747097015</internalNodes>
          <leafValues>0.02941949851810932 -0.5477228164672852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.004130305722355843</internalNodes>
          <leafValues>0.053767528384923935 -0.2714528441429138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 636 -0.004292644560337067</internalNodes>
          <leafValues>0.1969403326511383 -0.09676104038953781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 641 0.002131994813680649</internalNodes>
          <leafValues>-0.10053499788045883 0.17423458397388458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 632 -0.042235396802425385</internalNodes>
          <leafValues>-0.4422677457332611 0.03480369970202446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 0.030631959438323975</internalNodes>
          <leafValues>0.05506552755832672 -0.287354052066803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.0034527089446783066</internalNodes>
          <leafValues>-0.05767875909805298 0.28171345591545105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 654 0.000405116006731987</internalNodes>
          <leafValues>-0.09256036579608917 0.15703460574150085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.12700124084949493</internalNodes>
          <leafValues>0.02714095264673233 -0.5989809632301331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.03087633103132248</internalNodes>
          <leafValues>0.29395532608032227 -0.05227543041110039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.0068284496665000916</internalNodes>
          <leafValues>0.16265654563903809 -0.08965513855218887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 0.005321674048900604</internalNodes>
          <leafValues>0.052521560341119766 -0.2850225865840912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.01062868908047676</internalNodes>
          <leafValues>-0.4408004879951477 0.030699849128723145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.02571195736527443</internalNodes>
          <leafValues>-0.38247591257095337 0.034545425325632095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.0025297775864601135</internalNodes>
          <leafValues>-0.07713255286216736 0.19142192602157593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.005605246871709824</internalNodes>
          <leafValues>-0.033952224999666214 0.38614621758461</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 2 -1.</_>
        <_>1 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 1 4 -1.</_>
        <_>0 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 1 12 -1.</_>
        <_>0 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 7 -1.</_>
        <_>1 0 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 17 -1.</_>
        <_>1 0 1 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 6 -1.</_>
        <_>0 0 3 3 2.</_>
        <_>3 3 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 10 -1.</_>
        <_>0 0 3 5 2.</_>
        <_>3 5 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 12 -1.</_>
        <_>0 0 3 6 2.</_>
        <_>3 6 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 15 -1.</_>
        <_>3 0 3 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 8 1 -1.</_>
        <_>4 0 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 15 -1.</_>
        <_>0 5 6 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 15 -1.</_>
        <_>6 0 6 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 7 4 -1.</_>
        <_>0 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 2 -1.</_>
        <_>1 1 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 8 -1.</_>
        <_>5 1 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 6 6 -1.</_>
        <_>0 4 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 14 15 -1.</_>
        <_>7 1 7 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 8 6 -1.</_>
        <_>0 4 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 1 10 -1.</_>
        <_>0 7 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 4 16 -1.</_>
        <_>2 2 2 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 10 6 -1.</_>
        <_>5 2 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 10 7 -1.</_>
        <_>5 2 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 10 17 -1.</_>
        <_>5 2 5 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 18 14 -1.</_>
        <_>6 2 6 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 19 12 -1.</_>
        <_>0 6 19 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 20 18 -1.</_>
        <_>0 11 20 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 11 -1.</_>
        <_>3 3 3 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 12 11 -1.</_>
        <_>6 3 6 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 18 15 -1.</_>
        <_>0 8 18 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 2 10 -1.</_>
        <_>0 9 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 12 2 -1.</_>
        <_>6 4 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 18 13 -1.</_>
        <_>6 4 6 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 18 16 -1.</_>
        <_>6 4 6 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 2 4 -1.</_>
        <_>1 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 10 12 -1.</_>
        <_>5 5 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 15 7 -1.</_>
        <_>5 6 5 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 15 5 -1.</_>
        <_>5 7 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 11 -1.</_>
        <_>6 7 6 11 3.</_>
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
        <_>0 7 11 3 -1.</_>
        <_>0 8 11 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 2 5 -1.</_>
        <_>1 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 2 5 -1.</_>
        <_>1 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 2 10 -1.</_>
        <_>0 14 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 8 6 -1.</_>
        <_>4 9 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 15 4 -1.</_>
        <_>5 9 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 1 4 -1.</_>
        <_>0 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 3 2 -1.</_>
        <_>1 11 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 8 5 -1.</_>
        <_>4 11 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 3 4 -1.</_>
        <_>0 14 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 8 3 -1.</_>
        <_>4 12 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 2 2 -1.</_>
        <_>1 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 3 6 -1.</_>
        <_>0 17 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 9 6 -1.</_>
        <_>3 14 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 9 3 -1.</_>
        <_>3 15 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 17 2 2 -1.</_>
        <_>1 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 2 -1.</_>
        <_>2 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 1 -1.</_>
        <_>3 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 7 6 -1.</_>
        <_>1 3 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 7 8 -1.</_>
        <_>1 4 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 11 2 -1.</_>
        <_>1 1 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 15 6 -1.</_>
        <_>1 2 15 2 3.</_>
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
        <_>1 1 2 2 -1.</_>
        <_>2 1 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 8 17 -1.</_>
        <_>5 1 4 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 14 19 -1.</_>
        <_>8 1 7 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 15 3 -1.</_>
        <_>1 2 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 2 9 -1.</_>
        <_>2 2 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 8 16 -1.</_>
        <_>5 2 4 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 8 18 -1.</_>
        <_>5 2 4 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 10 5 -1.</_>
        <_>6 2 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 12 6 -1.</_>
        <_>7 2 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 6 6 -1.</_>
        <_>4 4 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 4 12 -1.</_>
        <_>1 5 2 6 2.</_>
        <_>3 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 6 1 -1.</_>
        <_>4 5 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 8 12 -1.</_>
        <_>5 6 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 1 8 -1.</_>
        <_>1 11 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 7 6 -1.</_>
        <_>1 9 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 12 6 -1.</_>
        <_>1 8 6 3 2.</_>
        <_>7 11 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 1 4 -1.</_>
        <_>1 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 18 10 -1.</_>
        <_>1 10 9 5 2.</_>
        <_>10 15 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 6 4 -1.</_>
        <_>4 11 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 8 8 -1.</_>
        <_>5 11 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 14 6 -1.</_>
        <_>1 13 7 3 2.</_>
        <_>8 16 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 1 6 -1.</_>
        <_>1 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 6 1 -1.</_>
        <_>3 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 9 4 -1.</_>
        <_>4 14 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 15 9 5 -1.</_>
        <_>4 15 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 16 2 4 -1.</_>
        <_>2 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 2 2 -1.</_>
        <_>3 0 1 2 2.</_>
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
        <_>2 0 2 2 -1.</_>
        <_>2 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 6 1 -1.</_>
        <_>4 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 2 8 -1.</_>
        <_>2 4 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 6 4 -1.</_>
        <_>2 2 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 12 20 -1.</_>
        <_>8 0 6 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 15 6 -1.</_>
        <_>2 2 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 1 6 -1.</_>
        <_>2 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 9 5 -1.</_>
        <_>5 1 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 12 8 -1.</_>
        <_>2 4 6 4 2.</_>
        <_>8 8 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 4 7 -1.</_>
        <_>4 6 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 2 8 -1.</_>
        <_>2 7 1 4 2.</_>
        <_>3 11 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 8 12 -1.</_>
        <_>2 11 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 10 6 -1.</_>
        <_>7 8 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 18 11 -1.</_>
        <_>8 8 6 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 14 12 -1.</_>
        <_>2 8 7 6 2.</_>
        <_>9 14 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 3 6 -1.</_>
        <_>3 10 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 15 3 -1.</_>
        <_>2 11 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 16 2 -1.</_>
        <_>2 11 16 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 14 8 -1.</_>
        <_>2 11 7 4 2.</_>
        <_>9 15 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 8 7 -1.</_>
        <_>6 13 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 1 6 -1.</_>
        <_>2 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 1 4 -1.</_>
        <_>2 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 3 2 -1.</_>
        <_>2 17 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 2 1 -1.</_>
        <_>4 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 3 1 -1.</_>
        <_>4 0 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 1 8 -1.</_>
        <_>3 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 3 8 -1.</_>
        <_>3 4 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 12 18 -1.</_>
        <_>3 0 6 9 2.</_>
        <_>9 9 6 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 9 9 -1.</_>
        <_>3 3 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 4 -1.</_>
        <_>3 2 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 10 -1.</_>
        <_>3 5 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 11 4 -1.</_>
        <_>3 2 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 11 8 -1.</_>
        <_>3 4 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 4 4 -1.</_>
        <_>3 1 2 2 2.</_>
        <_>5 3 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 9 4 -1.</_>
        <_>6 1 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 10 3 -1.</_>
        <_>8 1 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 4 10 -1.</_>
        <_>3 2 2 5 2.</_>
        <_>5 7 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 10 10 -1.</_>
        <_>8 2 5 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 16 18 -1.</_>
        <_>3 2 8 9 2.</_>
        <_>11 11 8 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 4 8 -1.</_>
        <_>3 4 2 4 2.</_>
        <_>5 8 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 6 9 -1.</_>
        <_>5 4 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 9 10 -1.</_>
        <_>6 4 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 9 1 -1.</_>
        <_>6 5 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 15 2 -1.</_>
        <_>8 5 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 2 6 -1.</_>
        <_>3 6 1 3 2.</_>
        <_>4 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 4 8 -1.</_>
        <_>3 6 2 4 2.</_>
        <_>5 10 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 2 4 -1.</_>
        <_>3 7 1 2 2.</_>
        <_>4 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 3 3 -1.</_>
        <_>4 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 15 3 -1.</_>
        <_>8 7 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 2 4 -1.</_>
        <_>3 8 1 2 2.</_>
        <_>4 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 4 4 -1.</_>
        <_>3 8 2 2 2.</_>
        <_>5 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 6 6 -1.</_>
        <_>3 8 3 3 2.</_>
        <_>6 11 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 12 4 -1.</_>
        <_>7 8 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 4 4 -1.</_>
        <_>3 9 2 2 2.</_>
        <_>5 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 4 4 -1.</_>
        <_>3 10 2 2 2.</_>
        <_>5 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 1 6 -1.</_>
        <_>3 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 10 2 -1.</_>
        <_>8 17 5 2 2.</_>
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
        <_>4 0 2 1 -1.</_>
        <_>5 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 2 -1.</_>
        <_>7 0 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 15 -1.</_>
        <_>7 0 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 8 20 -1.</_>
        <_>8 0 4 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 6 6 -1.</_>
        <_>4 2 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 13 4 -1.</_>
        <_>4 2 13 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 15 12 -1.</_>
        <_>4 6 15 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 1 6 -1.</_>
        <_>4 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 1 12 -1.</_>
        <_>4 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 2 4 -1.</_>
        <_>4 2 1 2 2.</_>
        <_>5 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 9 3 -1.</_>
        <_>7 2 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 2 9 -1.</_>
        <_>4 6 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 6 4 -1.</_>
        <_>4 3 3 2 2.</_>
        <_>7 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 6 6 -1.</_>
        <_>4 3 3 3 2.</_>
        <_>7 6 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 8 6 -1.</_>
        <_>4 5 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 9 3 -1.</_>
        <_>7 4 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 3 2 -1.</_>
        <_>5 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 4 -1.</_>
        <_>4 5 1 2 2.</_>
        <_>5 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 6 -1.</_>
        <_>4 5 1 3 2.</_>
        <_>5 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 8 -1.</_>
        <_>4 5 1 4 2.</_>
        <_>5 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 6 4 -1.</_>
        <_>6 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 9 1 -1.</_>
        <_>7 5 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 15 15 -1.</_>
        <_>4 10 15 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 3 2 -1.</_>
        <_>5 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 2 4 -1.</_>
        <_>4 6 1 2 2.</_>
        <_>5 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 2 6 -1.</_>
        <_>4 6 1 3 2.</_>
        <_>5 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 9 1 -1.</_>
        <_>7 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 9 3 -1.</_>
        <_>4 7 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 3 1 -1.</_>
        <_>5 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 2 4 -1.</_>
        <_>4 7 1 2 2.</_>
        <_>5 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 10 12 -1.</_>
        <_>9 7 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 16 12 -1.</_>
        <_>4 13 16 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 3 1 -1.</_>
        <_>5 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 2 4 -1.</_>
        <_>4 8 1 2 2.</_>
        <_>5 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 2 6 -1.</_>
        <_>4 8 1 3 2.</_>
        <_>5 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 2 4 -1.</_>
        <_>4 9 1 2 2.</_>
        <_>5 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 9 3 -1.</_>
        <_>4 11 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 15 10 -1.</_>
        <_>4 15 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 10 4 -1.</_>
        <_>4 14 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 8 6 -1.</_>
        <_>4 13 4 3 2.</_>
        <_>8 16 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 6 6 -1.</_>
        <_>4 15 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 6 6 -1.</_>
        <_>4 14 3 3 2.</_>
        <_>7 17 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 7 2 -1.</_>
        <_>4 15 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 14 6 -1.</_>
        <_>4 17 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 18 8 2 -1.</_>
        <_>8 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 12 1 -1.</_>
        <_>8 19 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 2 1 -1.</_>
        <_>6 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 4 14 -1.</_>
        <_>5 0 2 7 2.</_>
        <_>7 7 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 4 -1.</_>
        <_>8 0 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 10 12 -1.</_>
        <_>10 0 5 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 14 14 -1.</_>
        <_>12 0 7 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 2 -1.</_>
        <_>5 1 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 6 -1.</_>
        <_>5 2 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 9 -1.</_>
        <_>5 3 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 11 16 -1.</_>
        <_>5 8 11 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 7 2 -1.</_>
        <_>5 2 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 3 1 -1.</_>
        <_>6 2 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 3 2 -1.</_>
        <_>6 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 3 1 -1.</_>
        <_>6 3 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 3 2 -1.</_>
        <_>6 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 2 4 -1.</_>
        <_>5 3 1 2 2.</_>
        <_>6 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 1 12 -1.</_>
        <_>5 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 3 7 -1.</_>
        <_>6 3 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 3 1 -1.</_>
        <_>6 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 3 2 -1.</_>
        <_>6 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 3 3 -1.</_>
        <_>6 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 9 1 -1.</_>
        <_>8 4 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 3 4 -1.</_>
        <_>5 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 6 -1.</_>
        <_>5 6 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 2 4 -1.</_>
        <_>5 5 1 2 2.</_>
        <_>6 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 3 3 -1.</_>
        <_>6 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 2 4 -1.</_>
        <_>5 6 1 2 2.</_>
        <_>6 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 3 3 -1.</_>
        <_>6 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 6 8 -1.</_>
        <_>7 6 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 3 2 -1.</_>
        <_>5 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 2 4 -1.</_>
        <_>5 7 1 2 2.</_>
        <_>6 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 1 -1.</_>
        <_>7 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 3 9 -1.</_>
        <_>5 10 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 9 6 -1.</_>
        <_>5 9 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 1 3 -1.</_>
        <_>5 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 2 4 -1.</_>
        <_>5 8 1 2 2.</_>
        <_>6 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 4 6 -1.</_>
        <_>7 8 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 4 6 -1.</_>
        <_>5 10 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 10 12 -1.</_>
        <_>5 12 10 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 2 2 -1.</_>
        <_>5 9 1 1 2.</_>
        <_>6 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 8 3 -1.</_>
        <_>5 10 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 2 2 -1.</_>
        <_>5 10 1 1 2.</_>
        <_>6 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 6 3 -1.</_>
        <_>8 12 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 3 2 -1.</_>
        <_>6 14 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 15 6 -1.</_>
        <_>5 17 15 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 3 1 -1.</_>
        <_>6 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 14 4 -1.</_>
        <_>12 15 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 6 1 -1.</_>
        <_>7 16 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 6 4 -1.</_>
        <_>5 16 3 2 2.</_>
        <_>8 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 18 12 2 -1.</_>
        <_>9 18 4 2 3.</_>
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
        <_>6 0 2 20 -1.</_>
        <_>6 10 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 4 -1.</_>
        <_>9 0 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 8 -1.</_>
        <_>9 0 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 5 6 -1.</_>
        <_>6 2 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 5 12 -1.</_>
        <_>6 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 7 3 -1.</_>
        <_>6 1 7 1 3.</_>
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
        <_>6 0 14 9 -1.</_>
        <_>13 0 7 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 8 4 -1.</_>
        <_>6 2 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 2 -1.</_>
        <_>6 1 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 3 3 -1.</_>
        <_>7 1 1 3 3.</_>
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
        <_>6 1 6 10 -1.</_>
        <_>8 1 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 9 1 -1.</_>
        <_>9 1 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 3 6 -1.</_>
        <_>6 3 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 10 9 -1.</_>
        <_>11 1 5 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 12 6 -1.</_>
        <_>6 1 6 3 2.</_>
        <_>12 4 6 3 2.</_>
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
        <_>6 1 14 12 -1.</_>
        <_>6 5 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 3 2 -1.</_>
        <_>7 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 2 4 -1.</_>
        <_>6 2 1 2 2.</_>
        <_>7 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 3 4 -1.</_>
        <_>7 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 2 -1.</_>
        <_>9 2 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 3 -1.</_>
        <_>9 2 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 7 6 -1.</_>
        <_>6 4 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 7 12 -1.</_>
        <_>6 6 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 2 -1.</_>
        <_>7 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 2 6 -1.</_>
        <_>6 3 1 3 2.</_>
        <_>7 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 4 -1.</_>
        <_>7 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 6 1 -1.</_>
        <_>8 3 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 1 -1.</_>
        <_>7 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 2 -1.</_>
        <_>7 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 11 -1.</_>
        <_>7 4 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 2 -1.</_>
        <_>8 4 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 2 -1.</_>
        <_>9 4 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 4 -1.</_>
        <_>6 4 3 2 2.</_>
        <_>9 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 9 3 -1.</_>
        <_>9 4 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 8 6 -1.</_>
        <_>6 6 8 2 3.</_>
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
        <_>6 5 2 8 -1.</_>
        <_>6 5 1 4 2.</_>
        <_>7 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 5 -1.</_>
        <_>7 5 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 1 -1.</_>
        <_>8 5 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 2 -1.</_>
        <_>8 5 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 10 5 -1.</_>
        <_>11 5 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 7 6 -1.</_>
        <_>6 7 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 14 15 -1.</_>
        <_>6 10 14 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 3 1 -1.</_>
        <_>7 6 1 1 3.</_>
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
        <_>6 6 3 3 -1.</_>
        <_>7 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 1 9 -1.</_>
        <_>6 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 3 4 -1.</_>
        <_>7 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 4 -1.</_>
        <_>8 6 2 4 3.</_>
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
        <_>6 6 6 4 -1.</_>
        <_>6 6 3 2 2.</_>
        <_>9 8 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 2 -1.</_>
        <_>6 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 12 5 -1.</_>
        <_>12 6 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 2 4 -1.</_>
        <_>6 7 1 2 2.</_>
        <_>7 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 1 -1.</_>
        <_>8 7 2 1 3.</_>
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
        <_>6 7 9 3 -1.</_>
        <_>6 8 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 1 3 -1.</_>
        <_>6 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 2 4 -1.</_>
        <_>6 8 1 2 2.</_>
        <_>7 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 5 3 -1.</_>
        <_>6 9 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 7 6 -1.</_>
        <_>6 10 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 3 6 -1.</_>
        <_>7 9 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 2 2 -1.</_>
        <_>6 10 1 1 2.</_>
        <_>7 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 2 5 -1.</_>
        <_>7 10 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 6 8 -1.</_>
        <_>6 14 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 14 4 -1.</_>
        <_>13 10 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 9 3 -1.</_>
        <_>6 12 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 3 6 -1.</_>
        <_>7 12 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 4 4 -1.</_>
        <_>8 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 8 4 -1.</_>
        <_>6 12 4 2 2.</_>
        <_>10 14 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 3 4 -1.</_>
        <_>7 13 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 8 6 -1.</_>
        <_>6 14 4 3 2.</_>
        <_>10 17 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 5 2 -1.</_>
        <_>6 15 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 8 6 -1.</_>
        <_>6 16 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 15 8 2 -1.</_>
        <_>6 15 4 1 2.</_>
        <_>10 16 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 15 5 2 -1.</_>
        <_>6 16 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 11 4 -1.</_>
        <_>6 18 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 17 10 2 -1.</_>
        <_>6 18 10 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 3 5 -1.</_>
        <_>8 0 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 3 8 -1.</_>
        <_>8 0 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 8 -1.</_>
        <_>9 0 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 9 5 -1.</_>
        <_>10 0 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 2 -1.</_>
        <_>8 1 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 4 -1.</_>
        <_>8 1 1 4 3.</_>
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
        <_>7 1 6 9 -1.</_>
        <_>7 4 6 3 3.</_>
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
        <_>7 2 3 3 -1.</_>
        <_>8 2 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 2 6 -1.</_>
        <_>7 2 1 3 2.</_>
        <_>8 5 1 3 2.</_>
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
        <_>7 2 6 4 -1.</_>
        <_>9 2 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 9 1 -1.</_>
        <_>10 2 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 5 3 -1.</_>
        <_>7 3 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 6 -1.</_>
        <_>7 4 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 1 -1.</_>
        <_>8 3 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 2 -1.</_>
        <_>8 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 2 3 -1.</_>
        <_>8 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 3 -1.</_>
        <_>8 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 2 6 -1.</_>
        <_>7 3 1 3 2.</_>
        <_>8 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 9 -1.</_>
        <_>9 3 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 9 1 -1.</_>
        <_>10 3 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 2 -1.</_>
        <_>10 3 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 6 -1.</_>
        <_>7 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 4 -1.</_>
        <_>7 3 3 2 2.</_>
        <_>10 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 4 4 -1.</_>
        <_>7 5 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 4 9 -1.</_>
        <_>7 6 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 5 6 -1.</_>
        <_>7 5 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 6 -1.</_>
        <_>7 5 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 3 1 -1.</_>
        <_>8 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 3 2 -1.</_>
        <_>8 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 3 3 -1.</_>
        <_>8 4 1 3 3.</_>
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
        <_>7 4 4 1 -1.</_>
        <_>9 4 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 6 8 -1.</_>
        <_>9 4 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 6 4 -1.</_>
        <_>7 4 3 2 2.</_>
        <_>10 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 9 3 -1.</_>
        <_>7 5 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 2 -1.</_>
        <_>8 5 1 2 3.</_>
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
        <_>7 5 3 4 -1.</_>
        <_>8 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 2 -1.</_>
        <_>9 5 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 4 -1.</_>
        <_>9 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 5 -1.</_>
        <_>9 5 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 4 8 -1.</_>
        <_>9 5 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 13 -1.</_>
        <_>9 5 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 12 8 -1.</_>
        <_>13 5 6 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 9 6 -1.</_>
        <_>7 7 9 2 3.</_>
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
        <_>7 6 3 2 -1.</_>
        <_>8 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 1 -1.</_>
        <_>9 6 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 4 -1.</_>
        <_>7 6 2 2 2.</_>
        <_>9 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 3 -1.</_>
        <_>9 6 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 4 -1.</_>
        <_>9 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 12 -1.</_>
        <_>7 6 2 6 2.</_>
        <_>9 12 2 6 2.</_>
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
        <_>7 6 3 2 -1.</_>
        <_>7 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 9 1 -1.</_>
        <_>10 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 1 -1.</_>
        <_>8 7 1 1 3.</_>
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
        <_>7 7 6 1 -1.</_>
        <_>9 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 2 6 -1.</_>
        <_>7 10 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 5 3 -1.</_>
        <_>7 9 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 6 7 -1.</_>
        <_>9 9 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 2 6 -1.</_>
        <_>7 12 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 7 -1.</_>
        <_>8 11 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 8 -1.</_>
        <_>8 11 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 12 3 -1.</_>
        <_>7 12 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 3 3 -1.</_>
        <_>8 13 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 3 6 -1.</_>
        <_>8 13 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 4 2 -1.</_>
        <_>9 13 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 9 6 -1.</_>
        <_>10 13 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 8 4 -1.</_>
        <_>7 13 4 2 2.</_>
        <_>11 15 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 12 2 -1.</_>
        <_>7 14 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 8 1 -1.</_>
        <_>11 14 4 1 2.</_>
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
        <_>7 15 3 5 -1.</_>
        <_>8 15 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 15 4 4 -1.</_>
        <_>7 15 2 2 2.</_>
        <_>9 17 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 6 4 -1.</_>
        <_>7 16 3 2 2.</_>
        <_>10 18 3 2 2.</_>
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
        <_>7 16 7 4 -1.</_>
        <_>7 18 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 17 6 3 -1.</_>
        <_>10 17 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 18 10 2 -1.</_>
        <_>12 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 19 9 1 -1.</_>
        <_>10 19 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 19 8 1 -1.</_>
        <_>11 19 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 6 -1.</_>
        <_>10 0 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 6 -1.</_>
        <_>8 2 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 10 6 -1.</_>
        <_>13 0 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 10 13 -1.</_>
        <_>13 0 5 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 6 -1.</_>
        <_>14 0 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 3 -1.</_>
        <_>9 1 1 3 3.</_>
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
        <_>8 1 3 5 -1.</_>
        <_>9 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 7 -1.</_>
        <_>9 1 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 2 6 -1.</_>
        <_>8 3 2 2 3.</_>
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
        <_>8 2 2 3 -1.</_>
        <_>9 2 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 3 -1.</_>
        <_>9 2 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 2 6 -1.</_>
        <_>8 4 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 5 9 -1.</_>
        <_>8 5 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 12 1 -1.</_>
        <_>14 2 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 3 -1.</_>
        <_>8 3 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 2 -1.</_>
        <_>9 3 1 2 2.</_>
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
        <_>9 3 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 4 -1.</_>
        <_>9 3 1 4 3.</_>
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
        <_>8 3 9 4 -1.</_>
        <_>11 3 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 4 8 -1.</_>
        <_>8 7 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 6 9 -1.</_>
        <_>8 6 6 3 3.</_>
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
        <_>8 4 2 2 -1.</_>
        <_>8 4 1 1 2.</_>
        <_>9 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 2 -1.</_>
        <_>9 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 3 -1.</_>
        <_>9 4 1 3 3.</_>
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
        <_>8 4 3 5 -1.</_>
        <_>9 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 8 -1.</_>
        <_>9 4 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 6 4 -1.</_>
        <_>8 4 3 2 2.</_>
        <_>11 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 5 6 -1.</_>
        <_>8 6 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 5 9 -1.</_>
        <_>8 7 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 2 1 -1.</_>
        <_>9 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 1 -1.</_>
        <_>9 5 1 1 3.</_>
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
        <_>8 5 6 3 -1.</_>
        <_>10 5 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 4 -1.</_>
        <_>10 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 12 -1.</_>
        <_>8 5 2 6 2.</_>
        <_>10 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 4 -1.</_>
        <_>8 5 3 2 2.</_>
        <_>11 7 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 8 12 -1.</_>
        <_>8 11 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 1 -1.</_>
        <_>9 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 2 4 -1.</_>
        <_>8 6 1 2 2.</_>
        <_>9 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 4 -1.</_>
        <_>8 6 2 2 2.</_>
        <_>10 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 3 -1.</_>
        <_>10 6 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 4 -1.</_>
        <_>10 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 5 -1.</_>
        <_>10 6 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 7 2 -1.</_>
        <_>8 7 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 1 -1.</_>
        <_>9 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 2 2 -1.</_>
        <_>8 7 1 1 2.</_>
        <_>9 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 1 -1.</_>
        <_>10 7 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 6 1 -1.</_>
        <_>10 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 5 -1.</_>
        <_>10 7 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 3 -1.</_>
        <_>8 8 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 2 -1.</_>
        <_>8 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 5 3 -1.</_>
        <_>8 9 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 10 -1.</_>
        <_>9 9 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 4 -1.</_>
        <_>8 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 2 -1.</_>
        <_>9 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 4 -1.</_>
        <_>9 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 10 -1.</_>
        <_>9 10 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 4 6 -1.</_>
        <_>8 12 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 4 9 -1.</_>
        <_>8 13 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 1 -1.</_>
        <_>9 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 2 -1.</_>
        <_>9 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 3 6 -1.</_>
        <_>9 11 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 3 8 -1.</_>
        <_>9 11 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 2 1 -1.</_>
        <_>9 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 1 -1.</_>
        <_>9 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 2 2 -1.</_>
        <_>8 12 1 1 2.</_>
        <_>9 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 2 2 -1.</_>
        <_>9 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 2 4 -1.</_>
        <_>9 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 1 8 -1.</_>
        <_>8 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 4 -1.</_>
        <_>9 12 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 7 -1.</_>
        <_>9 12 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 3 -1.</_>
        <_>8 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 1 6 -1.</_>
        <_>8 15 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 3 4 -1.</_>
        <_>9 13 1 4 3.</_>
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
        <_>8 13 3 2 -1.</_>
        <_>8 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 8 6 -1.</_>
        <_>8 15 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 11 6 -1.</_>
        <_>8 15 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 6 -1.</_>
        <_>14 14 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 4 4 -1.</_>
        <_>8 16 2 2 2.</_>
        <_>10 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 5 2 -1.</_>
        <_>8 18 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 1 2 -1.</_>
        <_>8 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 9 2 -1.</_>
        <_>8 19 9 1 2.</_>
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
        <_>9 0 3 4 -1.</_>
        <_>10 0 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 2 10 -1.</_>
        <_>9 0 1 5 2.</_>
        <_>10 5 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 6 1 -1.</_>
        <_>12 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 2 -1.</_>
        <_>10 1 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 2 4 -1.</_>
        <_>9 1 1 2 2.</_>
        <_>10 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 2 6 -1.</_>
        <_>9 1 1 3 2.</_>
        <_>10 4 1 3 2.</_>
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
        <_>9 1 2 8 -1.</_>
        <_>9 1 1 4 2.</_>
        <_>10 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 2 9 -1.</_>
        <_>9 4 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 4 6 -1.</_>
        <_>9 3 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 10 11 -1.</_>
        <_>14 1 5 11 2.</_>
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
        <_>9 2 2 3 -1.</_>
        <_>10 2 1 3 2.</_>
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
        <_>9 2 2 8 -1.</_>
        <_>9 2 1 4 2.</_>
        <_>10 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 2 5 -1.</_>
        <_>10 2 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 5 -1.</_>
        <_>10 2 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 3 6 -1.</_>
        <_>9 4 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 10 16 -1.</_>
        <_>14 2 5 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 2 -1.</_>
        <_>10 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 3 -1.</_>
        <_>10 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 4 -1.</_>
        <_>10 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 6 -1.</_>
        <_>9 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 4 2 -1.</_>
        <_>9 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 5 6 -1.</_>
        <_>9 5 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 1 -1.</_>
        <_>10 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 2 -1.</_>
        <_>10 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 2 6 -1.</_>
        <_>9 4 1 3 2.</_>
        <_>10 7 1 3 2.</_>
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
        <_>9 4 3 4 -1.</_>
        <_>9 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 5 4 -1.</_>
        <_>9 6 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 11 15 -1.</_>
        <_>9 9 11 5 3.</_>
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
        <_>9 5 2 12 -1.</_>
        <_>9 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 9 14 -1.</_>
        <_>9 12 9 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 4 2 -1.</_>
        <_>11 6 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 12 -1.</_>
        <_>9 12 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 11 12 -1.</_>
        <_>9 10 11 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 1 6 -1.</_>
        <_>9 9 1 2 3.</_>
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
        <_>9 7 2 12 -1.</_>
        <_>9 13 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 10 12 -1.</_>
        <_>9 11 10 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 1 10 -1.</_>
        <_>9 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 9 12 -1.</_>
        <_>9 12 9 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 1 8 -1.</_>
        <_>9 13 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 2 -1.</_>
        <_>9 10 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 4 -1.</_>
        <_>9 11 2 2 2.</_>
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
        <_>9 10 2 2 -1.</_>
        <_>9 10 1 1 2.</_>
        <_>10 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 2 -1.</_>
        <_>10 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 4 -1.</_>
        <_>9 10 1 2 2.</_>
        <_>10 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 1 8 -1.</_>
        <_>9 14 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 6 4 -1.</_>
        <_>9 10 3 2 2.</_>
        <_>12 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 7 6 -1.</_>
        <_>9 13 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 3 1 -1.</_>
        <_>10 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 2 -1.</_>
        <_>10 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 1 6 -1.</_>
        <_>9 14 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 1 8 -1.</_>
        <_>9 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 2 -1.</_>
        <_>9 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 3 4 -1.</_>
        <_>9 13 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 6 4 -1.</_>
        <_>9 11 3 2 2.</_>
        <_>12 13 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 10 9 -1.</_>
        <_>9 14 10 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 5 -1.</_>
        <_>10 12 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 3 8 -1.</_>
        <_>10 12 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 6 7 -1.</_>
        <_>11 12 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 3 3 -1.</_>
        <_>10 13 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 3 5 -1.</_>
        <_>10 13 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 1 2 -1.</_>
        <_>9 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 10 4 -1.</_>
        <_>9 15 5 2 2.</_>
        <_>14 17 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 2 -1.</_>
        <_>9 16 2 1 2.</_>
        <_>11 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 6 4 -1.</_>
        <_>9 16 3 2 2.</_>
        <_>12 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 2 2 -1.</_>
        <_>9 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 19 6 1 -1.</_>
        <_>12 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 10 2 -1.</_>
        <_>10 1 10 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 2 4 -1.</_>
        <_>10 1 1 2 2.</_>
        <_>11 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 2 4 -1.</_>
        <_>11 1 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 3 4 -1.</_>
        <_>11 1 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 3 5 -1.</_>
        <_>11 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 8 2 -1.</_>
        <_>10 2 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 2 6 -1.</_>
        <_>10 2 1 3 2.</_>
        <_>11 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 2 8 -1.</_>
        <_>10 2 1 4 2.</_>
        <_>11 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 2 2 -1.</_>
        <_>11 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 3 2 -1.</_>
        <_>11 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 2 3 -1.</_>
        <_>11 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 3 6 -1.</_>
        <_>10 5 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 4 9 -1.</_>
        <_>10 6 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 1 -1.</_>
        <_>11 4 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 2 -1.</_>
        <_>11 4 1 2 3.</_>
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
        <_>10 4 8 14 -1.</_>
        <_>14 4 4 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 5 12 -1.</_>
        <_>10 8 5 4 3.</_>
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
        <_>10 6 3 1 -1.</_>
        <_>11 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 3 2 -1.</_>
        <_>11 6 1 2 3.</_>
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
        <_>10 6 3 3 -1.</_>
        <_>11 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 3 4 -1.</_>
        <_>11 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 2 12 -1.</_>
        <_>10 12 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 4 -1.</_>
        <_>10 7 1 2 2.</_>
        <_>11 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 10 -1.</_>
        <_>10 12 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 2 2 -1.</_>
        <_>10 8 1 1 2.</_>
        <_>11 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 1 10 -1.</_>
        <_>10 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 6 9 -1.</_>
        <_>13 8 3 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 1 9 -1.</_>
        <_>10 12 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 1 8 -1.</_>
        <_>10 13 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 2 4 -1.</_>
        <_>10 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 10 6 -1.</_>
        <_>15 10 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 3 -1.</_>
        <_>10 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 8 -1.</_>
        <_>10 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 3 7 -1.</_>
        <_>11 12 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 3 3 -1.</_>
        <_>11 13 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 1 6 -1.</_>
        <_>10 16 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 2 -1.</_>
        <_>10 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 6 4 -1.</_>
        <_>10 14 3 2 2.</_>
        <_>13 16 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 3 4 -1.</_>
        <_>11 15 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 9 5 -1.</_>
        <_>13 15 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 4 3 -1.</_>
        <_>10 16 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 8 3 -1.</_>
        <_>14 15 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 6 1 -1.</_>
        <_>14 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 19 -1.</_>
        <_>15 0 4 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 4 -1.</_>
        <_>11 2 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 9 2 -1.</_>
        <_>11 1 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 3 4 -1.</_>
        <_>12 1 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 6 4 -1.</_>
        <_>11 3 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 3 -1.</_>
        <_>12 2 1 3 3.</_>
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
        <_>11 2 3 4 -1.</_>
        <_>12 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 1 -1.</_>
        <_>12 3 1 1 3.</_>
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
        <_>11 3 2 6 -1.</_>
        <_>11 3 1 3 2.</_>
        <_>12 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 6 8 -1.</_>
        <_>11 3 3 4 2.</_>
        <_>14 7 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 9 5 -1.</_>
        <_>14 3 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 8 6 -1.</_>
        <_>11 3 4 3 2.</_>
        <_>15 6 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 2 2 -1.</_>
        <_>12 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 3 3 -1.</_>
        <_>12 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 2 6 -1.</_>
        <_>11 4 1 3 2.</_>
        <_>12 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 2 4 -1.</_>
        <_>12 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 4 2 -1.</_>
        <_>11 5 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 3 1 -1.</_>
        <_>12 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 3 3 -1.</_>
        <_>12 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 2 6 -1.</_>
        <_>11 6 1 3 2.</_>
        <_>12 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 3 9 -1.</_>
        <_>12 6 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 3 2 -1.</_>
        <_>12 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 5 10 -1.</_>
        <_>11 12 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 1 10 -1.</_>
        <_>11 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 2 2 -1.</_>
        <_>11 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 4 -1.</_>
        <_>11 8 2 2 2.</_>
        <_>13 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 8 3 -1.</_>
        <_>11 9 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 4 3 -1.</_>
        <_>11 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 3 5 -1.</_>
        <_>12 12 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 4 4 -1.</_>
        <_>11 13 2 2 2.</_>
        <_>13 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 3 5 -1.</_>
        <_>12 14 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 1 3 -1.</_>
        <_>11 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 1 4 -1.</_>
        <_>11 18 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 4 14 -1.</_>
        <_>12 1 2 7 2.</_>
        <_>14 8 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 8 13 -1.</_>
        <_>16 1 4 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 6 5 -1.</_>
        <_>14 2 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 3 1 -1.</_>
        <_>13 3 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 2 2 -1.</_>
        <_>13 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 2 4 -1.</_>
        <_>12 3 1 2 2.</_>
        <_>13 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 2 8 -1.</_>
        <_>12 3 1 4 2.</_>
        <_>13 7 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 3 13 -1.</_>
        <_>13 3 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 3 2 -1.</_>
        <_>13 4 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 2 8 -1.</_>
        <_>12 4 1 4 2.</_>
        <_>13 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 6 14 -1.</_>
        <_>12 11 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 7 12 -1.</_>
        <_>12 9 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 2 6 -1.</_>
        <_>12 7 1 3 2.</_>
        <_>13 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 3 5 -1.</_>
        <_>13 7 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 3 6 -1.</_>
        <_>12 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 4 4 -1.</_>
        <_>12 9 2 2 2.</_>
        <_>14 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 2 2 -1.</_>
        <_>12 10 1 1 2.</_>
        <_>13 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 4 4 -1.</_>
        <_>12 10 2 2 2.</_>
        <_>14 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 2 5 -1.</_>
        <_>13 11 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 3 9 -1.</_>
        <_>13 11 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 2 6 -1.</_>
        <_>12 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 4 4 -1.</_>
        <_>12 11 2 2 2.</_>
        <_>14 13 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 2 4 -1.</_>
        <_>13 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 4 2 -1.</_>
        <_>12 12 2 1 2.</_>
        <_>14 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 2 8 -1.</_>
        <_>12 16 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 8 2 -1.</_>
        <_>16 12 4 2 2.</_>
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
        <_>12 14 4 2 -1.</_>
        <_>12 14 2 1 2.</_>
        <_>14 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 4 1 -1.</_>
        <_>15 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 5 3 -1.</_>
        <_>13 3 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 2 4 -1.</_>
        <_>13 6 1 2 2.</_>
        <_>14 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 4 9 -1.</_>
        <_>13 9 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 3 1 -1.</_>
        <_>14 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 4 6 -1.</_>
        <_>13 7 2 3 2.</_>
        <_>15 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 5 9 -1.</_>
        <_>13 10 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 1 9 -1.</_>
        <_>13 11 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 4 4 -1.</_>
        <_>13 8 2 2 2.</_>
        <_>15 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 4 6 -1.</_>
        <_>13 8 2 3 2.</_>
        <_>15 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 3 6 -1.</_>
        <_>13 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 3 9 -1.</_>
        <_>13 11 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 2 9 -1.</_>
        <_>13 12 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 4 6 -1.</_>
        <_>13 9 2 3 2.</_>
        <_>15 12 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 6 4 -1.</_>
        <_>13 9 3 2 2.</_>
        <_>16 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 2 2 -1.</_>
        <_>13 10 1 1 2.</_>
        <_>14 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 4 4 -1.</_>
        <_>13 10 2 2 2.</_>
        <_>15 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 1 3 -1.</_>
        <_>13 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 1 4 -1.</_>
        <_>13 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 2 2 -1.</_>
        <_>13 12 1 1 2.</_>
        <_>14 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 4 2 -1.</_>
        <_>13 12 2 1 2.</_>
        <_>15 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 13 6 1 -1.</_>
        <_>15 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 18 7 2 -1.</_>
        <_>13 19 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 2 1 -1.</_>
        <_>15 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 3 1 -1.</_>
        <_>15 0 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 2 2 -1.</_>
        <_>15 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 1 -1.</_>
        <_>16 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 3 1 -1.</_>
        <_>15 1 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 6 1 -1.</_>
        <_>17 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 2 9 -1.</_>
        <_>14 7 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 1 9 -1.</_>
        <_>14 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 2 6 -1.</_>
        <_>14 6 1 3 2.</_>
        <_>15 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 2 9 -1.</_>
        <_>14 9 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 10 -1.</_>
        <_>17 6 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 2 6 -1.</_>
        <_>14 7 1 3 2.</_>
        <_>15 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 4 6 -1.</_>
        <_>14 7 2 3 2.</_>
        <_>16 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 1 9 -1.</_>
        <_>14 11 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 2 2 -1.</_>
        <_>14 9 1 1 2.</_>
        <_>15 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 2 4 -1.</_>
        <_>14 9 1 2 2.</_>
        <_>15 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 2 6 -1.</_>
        <_>14 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 2 2 -1.</_>
        <_>14 10 1 1 2.</_>
        <_>15 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 1 6 -1.</_>
        <_>14 12 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 2 4 -1.</_>
        <_>14 10 1 2 2.</_>
        <_>15 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 4 2 -1.</_>
        <_>14 10 2 1 2.</_>
        <_>16 11 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 2 2 -1.</_>
        <_>14 11 1 1 2.</_>
        <_>15 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 16 3 4 -1.</_>
        <_>14 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 2 1 -1.</_>
        <_>16 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 2 2 -1.</_>
        <_>16 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 4 2 -1.</_>
        <_>15 1 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 5 4 -1.</_>
        <_>15 2 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 3 4 -1.</_>
        <_>15 3 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 3 12 -1.</_>
        <_>15 6 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 3 12 -1.</_>
        <_>15 8 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 2 8 -1.</_>
        <_>15 7 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 5 10 -1.</_>
        <_>15 8 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 2 6 -1.</_>
        <_>15 9 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 2 4 -1.</_>
        <_>15 8 1 2 2.</_>
        <_>16 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 1 9 -1.</_>
        <_>15 11 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 4 4 -1.</_>
        <_>17 8 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 1 3 -1.</_>
        <_>15 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 2 2 -1.</_>
        <_>15 10 1 1 2.</_>
        <_>16 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 14 2 6 -1.</_>
        <_>15 14 1 3 2.</_>
        <_>16 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 18 1 2 -1.</_>
        <_>15 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 18 3 1 -1.</_>
        <_>16 18 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 1 -1.</_>
        <_>17 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 2 -1.</_>
        <_>17 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 3 2 -1.</_>
        <_>17 0 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 2 -1.</_>
        <_>16 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 4 -1.</_>
        <_>16 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 3 9 -1.</_>
        <_>17 5 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 12 2 8 -1.</_>
        <_>16 12 1 4 2.</_>
        <_>17 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 14 2 1 -1.</_>
        <_>17 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 17 2 1 -1.</_>
        <_>17 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 18 1 2 -1.</_>
        <_>16 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 2 1 -1.</_>
        <_>18 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 1 4 -1.</_>
        <_>17 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 10 3 10 -1.</_>
        <_>17 15 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 14 1 4 -1.</_>
        <_>17 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 15 2 5 -1.</_>
        <_>18 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 1 -1.</_>
        <_>19 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 1 4 -1.</_>
        <_>18 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 3 -1.</_>
        <_>19 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 6 -1.</_>
        <_>19 0 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 4 -1.</_>
        <_>18 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 1 8 -1.</_>
        <_>18 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 1 -1.</_>
        <_>19 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 2 -1.</_>
        <_>19 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 6 -1.</_>
        <_>19 3 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 12 -1.</_>
        <_>18 3 1 6 2.</_>
        <_>19 9 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 3 2 12 -1.</_>
        <_>18 7 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 8 -1.</_>
        <_>18 10 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 12 1 8 -1.</_>
        <_>18 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 14 2 6 -1.</_>
        <_>19 14 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 17 2 2 -1.</_>
        <_>18 17 1 1 2.</_>
        <_>19 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 17 2 3 -1.</_>
        <_>19 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 2 1 18 -1.</_>
        <_>19 8 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 3 1 12 -1.</_>
        <_>19 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 5 1 8 -1.</_>
        <_>19 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 6 1 12 -1.</_>
        <_>19 12 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 10 1 4 -1.</_>
        <_>19 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 12 1 2 -1.</_>
        <_>19 13 1 1 2.</_>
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
  </features>
</cascade>
</opencv_storage>

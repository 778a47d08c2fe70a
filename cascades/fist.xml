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
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.2523434162139893</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 193 -0.08037042617797852</internalNodes>
          <leafValues>0.6054028272628784 -0.6115214228630066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.120049387216568</internalNodes>
          <leafValues>0.6802710294723511 -0.39615288376808167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 715 0.11006304621696472</internalNodes>
          <leafValues>-0.2607966959476471 0.7459423542022705</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 0.01798205077648163</internalNodes>
          <leafValues>-0.2024875432252884 0.7181456685066223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 -0.009146228432655334</internalNodes>
          <leafValues>0.5213421583175659 -0.21053022146224976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 538 -0.011168494820594788</internalNodes>
          <leafValues>0.3595258593559265 -0.3679914176464081</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 0.0015526749193668365</internalNodes>
          <leafValues>-0.2948925197124481 0.34812667965888977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 -0.003426961600780487</internalNodes>
          <leafValues>0.5102684497833252 -0.12489502131938934</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.1637275218963623</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 101 -0.26123589277267456</internalNodes>
          <leafValues>0.6218731999397278 -0.3758782148361206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 745 0.047311440110206604</internalNodes>
          <leafValues>-0.25275811553001404 0.5159422755241394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 -0.0056093111634254456</internalNodes>
          <leafValues>0.31653809547424316 -0.35231682658195496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.06170669198036194</internalNodes>
          <leafValues>0.47771233320236206 -0.21990758180618286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 505 0.010525614023208618</internalNodes>
          <leafValues>-0.17049027979373932 0.5511793494224548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 468 -0.013678178191184998</internalNodes>
          <leafValues>0.659455418586731 -0.14166849851608276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.038466677069664</internalNodes>
          <leafValues>0.4383370280265808 -0.19216758012771606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 597 -0.0017648227512836456</internalNodes>
          <leafValues>0.25270646810531616 -0.3997894823551178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 567 0.0012479275465011597</internalNodes>
          <leafValues>-0.29493361711502075 0.21411538124084473</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.0779605358839035</internalNodes>
          <leafValues>-0.8327348232269287 0.078678198158741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.007268097251653671</internalNodes>
          <leafValues>-0.1303321272134781 0.5030247569084167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 -0.008387506008148193</internalNodes>
          <leafValues>0.4532374441623688 -0.1216939240694046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.003269374370574951</internalNodes>
          <leafValues>0.14171388745307922 -0.44603317975997925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 580 0.001479029655456543</internalNodes>
          <leafValues>-0.18891936540603638 0.32703688740730286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.07578223943710327</internalNodes>
          <leafValues>-0.7456161379814148 0.09526849538087845</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 771 -0.004776604473590851</internalNodes>
          <leafValues>0.40515419840812683 -0.1426493227481842</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.1648192405700684</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 27 -0.13576960563659668</internalNodes>
          <leafValues>0.5302375555038452 -0.3523809611797333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 717 0.08470141887664795</internalNodes>
          <leafValues>-0.30191367864608765 0.49871575832366943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.04637077450752258</internalNodes>
          <leafValues>0.38207682967185974 -0.24929863214492798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 639 -0.005557209253311157</internalNodes>
          <leafValues>0.22637349367141724 -0.3705710768699646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 0.004841558635234833</internalNodes>
          <leafValues>-0.1923023909330368 0.49216675758361816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.0011863559484481812</internalNodes>
          <leafValues>0.2855508029460907 -0.27423205971717834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 582 -0.0047190189361572266</internalNodes>
          <leafValues>0.39392775297164917 -0.2073204517364502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 484 0.004674315452575684</internalNodes>
          <leafValues>-0.16800811886787415 0.35089361667633057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.0021264739334583282</internalNodes>
          <leafValues>-0.11866599321365356 0.39129266142845154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 0.00039330311119556427</internalNodes>
          <leafValues>-0.23970083892345428 0.17889170348644257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 0.017762981355190277</internalNodes>
          <leafValues>-0.0770348459482193 0.6615175008773804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.06666217744350433</internalNodes>
          <leafValues>-0.4641171395778656 0.10373039543628693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.001334860920906067</internalNodes>
          <leafValues>0.16680118441581726 -0.24013623595237732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 741 0.13208115100860596</internalNodes>
          <leafValues>-0.098607137799263 0.4314313530921936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 746 0.004436220973730087</internalNodes>
          <leafValues>-0.09874285012483597 0.43599215149879456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.03820827603340149</internalNodes>
          <leafValues>-0.9342487454414368 0.05241914093494415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 742 0.0017911223694682121</internalNodes>
          <leafValues>-0.14959441125392914 0.2825109660625458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.19979116320610046</internalNodes>
          <leafValues>-0.6727615594863892 0.06270147114992142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.0018122196197509766</internalNodes>
          <leafValues>0.08830039948225021 -0.4271116256713867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 -0.00789877213537693</internalNodes>
          <leafValues>0.48810437321662903 -0.09201216697692871</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.039039433002471924</internalNodes>
          <leafValues>0.08931395411491394 -0.4822801947593689</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.004762690514326096</internalNodes>
          <leafValues>0.29478806257247925 -0.1416371911764145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.0014753490686416626</internalNodes>
          <leafValues>0.20364177227020264 -0.21320132911205292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 633 -0.1550329625606537</internalNodes>
          <leafValues>0.5557434558868408 -0.07715627551078796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 0.004142284393310547</internalNodes>
          <leafValues>0.13687339425086975 -0.30072399973869324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.24464553594589233</internalNodes>
          <leafValues>0.03788737207651138 -0.8496322631835938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.011315993964672089</internalNodes>
          <leafValues>-0.5077171921730042 0.06546782702207565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 0.006118938326835632</internalNodes>
          <leafValues>-0.1121724396944046 0.4017171859741211</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.0222114324569702</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 221 -0.019809231162071228</internalNodes>
          <leafValues>0.458622545003891 -0.27799227833747864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 727 0.06146211922168732</internalNodes>
          <leafValues>-0.20586362481117249 0.3961528539657593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 0.005958035588264465</internalNodes>
          <leafValues>-0.35030245780944824 0.23589374125003815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.033497154712677</internalNodes>
          <leafValues>0.29163989424705505 -0.2564929127693176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 0.014958128333091736</internalNodes>
          <leafValues>-0.17144407331943512 0.505622923374176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 600 -0.005444325506687164</internalNodes>
          <leafValues>0.29136642813682556 -0.19265538454055786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.009207256138324738</internalNodes>
          <leafValues>0.18888671696186066 -0.29996463656425476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 0.00445479154586792</internalNodes>
          <leafValues>0.13126786053180695 -0.41101279854774475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 541 0.02084122598171234</internalNodes>
          <leafValues>-0.10324620455503464 0.7123399972915649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 468 0.010897338390350342</internalNodes>
          <leafValues>-0.047693945467472076 0.6668733358383179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 0.0017381906509399414</internalNodes>
          <leafValues>-0.19322188198566437 0.18173852562904358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 769 0.04838751256465912</internalNodes>
          <leafValues>-0.12783610820770264 0.3102892339229584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 754 -0.0026253797113895416</internalNodes>
          <leafValues>0.31678876280784607 -0.11925218254327774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.027105197310447693</internalNodes>
          <leafValues>0.3146255612373352 -0.1174367144703865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.09020352363586426</internalNodes>
          <leafValues>-0.059255391359329224 0.6690003275871277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.07585622370243073</internalNodes>
          <leafValues>0.06741292774677277 -0.7950392365455627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.04037991166114807</internalNodes>
          <leafValues>0.09831608831882477 -0.3400803208351135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 -0.15725398063659668</internalNodes>
          <leafValues>-0.3735460042953491 0.1088237315416336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.002091166563332081</internalNodes>
          <leafValues>-0.4012385904788971 0.0769101232290268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.11030399799346924</internalNodes>
          <leafValues>-0.5907915830612183 0.052472759038209915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 710 0.008212339133024216</internalNodes>
          <leafValues>-0.09380016475915909 0.3995591700077057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 546 -0.001054428517818451</internalNodes>
          <leafValues>0.1703348010778427 -0.18530482053756714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 598 -0.010782122611999512</internalNodes>
          <leafValues>-0.35296428203582764 0.09280943870544434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.409828245639801</internalNodes>
          <leafValues>-0.5976898670196533 0.05375383794307709</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 -0.024097688496112823</internalNodes>
          <leafValues>0.3785174787044525 -0.09501022845506668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.1546575427055359</internalNodes>
          <leafValues>0.1649710088968277 -0.1958714872598648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 656 -0.0018317950889468193</internalNodes>
          <leafValues>0.4359305799007416 -0.09638898819684982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 -0.13844016194343567</internalNodes>
          <leafValues>-0.5229701399803162 0.07495232671499252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 -0.07741478085517883</internalNodes>
          <leafValues>-0.45116478204727173 0.07861116528511047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 508 0.028338655829429626</internalNodes>
          <leafValues>-0.07183554768562317 0.5476625561714172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 -0.00022395513951778412</internalNodes>
          <leafValues>0.14096318185329437 -0.30591773986816406</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>39</maxWeakCount>
      <stageThreshold>-1.0726301670074463</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 40 -0.15316832065582275</internalNodes>
          <leafValues>0.5523145198822021 -0.23999999463558197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 703 0.049650534987449646</internalNodes>
          <leafValues>-0.26943647861480713 0.36316540837287903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.167059063911438</internalNodes>
          <leafValues>0.2326200306415558 -0.23960115015506744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 -0.009203977882862091</internalNodes>
          <leafValues>0.24215304851531982 -0.16750164330005646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.03677535057067871</internalNodes>
          <leafValues>-0.07595756649971008 0.7151412963867188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 0.021909408271312714</internalNodes>
          <leafValues>-0.0549171082675457 0.7167884707450867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 0.001321297138929367</internalNodes>
          <leafValues>0.09928864240646362 -0.39545780420303345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.14005455374717712</internalNodes>
          <leafValues>-0.7519130110740662 0.056331053376197815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 701 0.040640369057655334</internalNodes>
          <leafValues>0.06209850311279297 -0.558426022529602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.006112109869718552</internalNodes>
          <leafValues>0.22966837882995605 -0.13813063502311707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.008479010313749313</internalNodes>
          <leafValues>-0.06749211251735687 0.6145763993263245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.08586239814758301</internalNodes>
          <leafValues>-0.6913707852363586 0.05277746170759201</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 686 0.001025967299938202</internalNodes>
          <leafValues>-0.2295488566160202 0.15426242351531982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 566 0.00027613528072834015</internalNodes>
          <leafValues>-0.2027793973684311 0.16276296973228455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 657 -0.030565015971660614</internalNodes>
          <leafValues>0.2791284918785095 -0.12818223237991333</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 750 -0.013823777437210083</internalNodes>
          <leafValues>0.4042922854423523 -0.12279906868934631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0007380289025604725</internalNodes>
          <leafValues>-0.3869291841983795 0.10020392388105392</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 0.0023795440793037415</internalNodes>
          <leafValues>-0.15141811966896057 0.2354772984981537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.02810695767402649</internalNodes>
          <leafValues>0.19050823152065277 -0.1903180480003357</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.06478235125541687</internalNodes>
          <leafValues>-0.5694376230239868 0.0529756061732769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0007118070498108864</internalNodes>
          <leafValues>0.10390372574329376 -0.3384091258049011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 0.010318540036678314</internalNodes>
          <leafValues>-0.13935257494449615 0.2539832890033722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 677 0.0018308870494365692</internalNodes>
          <leafValues>-0.13277894258499146 0.2747535705566406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.1271463930606842</internalNodes>
          <leafValues>-0.678059458732605 0.05427107959985733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.0012097517028450966</internalNodes>
          <leafValues>-0.10439331829547882 0.32835423946380615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.0007601268589496613</internalNodes>
          <leafValues>-0.2536076307296753 0.120052270591259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 624 0.006644291803240776</internalNodes>
          <leafValues>0.040875934064388275 -0.7433393597602844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 588 0.0026813410222530365</internalNodes>
          <leafValues>-0.11865789443254471 0.2785476744174957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 -0.09024307131767273</internalNodes>
          <leafValues>-0.7286871075630188 0.042755577713251114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 792 -0.003231186419725418</internalNodes>
          <leafValues>-0.5805463790893555 0.05165893957018852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.005768910050392151</internalNodes>
          <leafValues>-0.1223047599196434 0.27636638283729553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.0077148377895355225</internalNodes>
          <leafValues>0.4308747351169586 -0.08840645849704742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 0.0019757747650146484</internalNodes>
          <leafValues>-0.19114096462726593 0.17186708748340607</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.02080249786376953</internalNodes>
          <leafValues>0.16442212462425232 -0.21653226017951965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.14277279376983643</internalNodes>
          <leafValues>-0.07232952862977982 0.4437694847583771</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 -0.0019743163138628006</internalNodes>
          <leafValues>0.4570613503456116 -0.06028042733669281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 620 -0.009246808476746082</internalNodes>
          <leafValues>-0.6876076459884644 0.04951782152056694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 813 -0.0016488879919052124</internalNodes>
          <leafValues>-0.2407091110944748 0.1167520210146904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.013317659497261047</internalNodes>
          <leafValues>0.15464992821216583 -0.19400937855243683</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-0.9795152544975281</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 107 -0.4675776958465576</internalNodes>
          <leafValues>0.5126737356185913 -0.09074410051107407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 -0.006929486989974976</internalNodes>
          <leafValues>0.2967888414859772 -0.19325298070907593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 531 -0.008350618183612823</internalNodes>
          <leafValues>0.17559295892715454 -0.2835519313812256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.003210555762052536</internalNodes>
          <leafValues>0.28231143951416016 -0.17114557325839996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 609 2.8692185878753662e-05</internalNodes>
          <leafValues>-0.3043229281902313 0.1659938246011734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 682 -0.05720752477645874</internalNodes>
          <leafValues>0.2630443572998047 -0.17063374817371368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 606 -0.0005796216428279877</internalNodes>
          <leafValues>0.1875627189874649 -0.18110458552837372</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 653 0.004598196595907211</internalNodes>
          <leafValues>-0.07809562981128693 0.5343154668807983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 782 0.0025417208671569824</internalNodes>
          <leafValues>0.15250352025032043 -0.3601243197917938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 0.017122194170951843</internalNodes>
          <leafValues>0.059176791459321976 -0.399655818939209</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 -0.07198576629161835</internalNodes>
          <leafValues>-0.7172372937202454 0.059667907655239105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.23247408866882324</internalNodes>
          <leafValues>-0.6295687556266785 0.052908752113580704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0034604109823703766</internalNodes>
          <leafValues>-0.29476219415664673 0.11285469681024551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.2430022954940796</internalNodes>
          <leafValues>-0.6276745200157166 0.058288946747779846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.003652583807706833</internalNodes>
          <leafValues>0.06275279819965363 -0.4329535663127899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 753 -0.004078231751918793</internalNodes>
          <leafValues>0.4256438910961151 -0.07468485832214355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.11755520105361938</internalNodes>
          <leafValues>0.13945262134075165 -0.2133062183856964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 555 0.0010232236236333847</internalNodes>
          <leafValues>-0.1289530098438263 0.21726730465888977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 0.008458837866783142</internalNodes>
          <leafValues>-0.0452825166285038 0.6588993668556213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 739 0.13096961379051208</internalNodes>
          <leafValues>-0.12080171704292297 0.2542213499546051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.0011472925543785095</internalNodes>
          <leafValues>0.12981121242046356 -0.2359117716550827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 -0.0006424169987440109</internalNodes>
          <leafValues>0.2048974484205246 -0.13941583037376404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 570 0.004409082233905792</internalNodes>
          <leafValues>0.05297352373600006 -0.563901424407959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.24358496069908142</internalNodes>
          <leafValues>-0.4151519238948822 0.06381216645240784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.025329306721687317</internalNodes>
          <leafValues>0.14294208586215973 -0.18695063889026642</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 511 0.009908035397529602</internalNodes>
          <leafValues>-0.06347119808197021 0.49102380871772766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.06724223494529724</internalNodes>
          <leafValues>0.15948019921779633 -0.21108955144882202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.03864490985870361</internalNodes>
          <leafValues>-0.0828222781419754 0.4488610327243805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.14774490892887115</internalNodes>
          <leafValues>-0.6820455193519592 0.05231346935033798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 -0.004142254590988159</internalNodes>
          <leafValues>0.3849189877510071 -0.08190535008907318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.08320695161819458</internalNodes>
          <leafValues>-0.4872436225414276 0.06307041645050049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 596 -0.005820408463478088</internalNodes>
          <leafValues>-0.3454996943473816 0.08441608399152756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.2380499392747879</internalNodes>
          <leafValues>-0.6326439380645752 0.043386757373809814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 6.12400472164154e-05</internalNodes>
          <leafValues>-0.19580933451652527 0.14515246450901031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 0.02008170634508133</internalNodes>
          <leafValues>-0.07081887125968933 0.42943188548088074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.005167131312191486</internalNodes>
          <leafValues>-0.7528637647628784 0.051938630640506744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 -0.1306280791759491</internalNodes>
          <leafValues>-0.5405907034873962 0.03507155552506447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 579 -0.006784429773688316</internalNodes>
          <leafValues>-0.4449509084224701 0.06838743388652802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.5629400014877319</internalNodes>
          <leafValues>0.6213833689689636 -0.04852178320288658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 711 -0.03442813456058502</internalNodes>
          <leafValues>0.5107782483100891 -0.053933314979076385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.0398712158203125</internalNodes>
          <leafValues>0.16860726475715637 -0.1837623417377472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.47689589858055115</internalNodes>
          <leafValues>-0.7102563381195068 0.040983621031045914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.02014876902103424</internalNodes>
          <leafValues>0.11004099994897842 -0.26509273052215576</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.0234088897705078</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 150 -0.38975632190704346</internalNodes>
          <leafValues>0.45586296916007996 -0.13881613314151764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.020723581314086914</internalNodes>
          <leafValues>0.2553844749927521 -0.23303332924842834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.003578823059797287</internalNodes>
          <leafValues>-0.12081058323383331 0.31739896535873413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 -0.002287358045578003</internalNodes>
          <leafValues>0.2938922047615051 -0.17422263324260712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 -0.001315413974225521</internalNodes>
          <leafValues>0.3457115888595581 -0.10449154675006866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 700 -0.0021963752806186676</internalNodes>
          <leafValues>0.12143535912036896 -0.2720758318901062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 702 -0.011203691363334656</internalNodes>
          <leafValues>0.2140766978263855 -0.17432264983654022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.013292863965034485</internalNodes>
          <leafValues>0.49026551842689514 -0.08609751611948013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.03215985745191574</internalNodes>
          <leafValues>0.3212515413761139 -0.11261863261461258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.01111748069524765</internalNodes>
          <leafValues>-0.04937634617090225 0.5041114091873169</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.0026250630617141724</internalNodes>
          <leafValues>-0.23039594292640686 0.21162109076976776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 576 0.0027826018631458282</internalNodes>
          <leafValues>-0.09084898978471756 0.37809523940086365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 809 0.0008991118520498276</internalNodes>
          <leafValues>0.10701834410429001 -0.29267990589141846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.08636946231126785</internalNodes>
          <leafValues>-0.8713522553443909 0.04192454367876053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 0.00193718820810318</internalNodes>
          <leafValues>0.07210815697908401 -0.34889596700668335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 474 0.010372845456004143</internalNodes>
          <leafValues>-0.06279498338699341 0.5408929586410522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 714 -0.01266845315694809</internalNodes>
          <leafValues>0.19723501801490784 -0.13354390859603882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 0.0030361302196979523</internalNodes>
          <leafValues>-0.11402107775211334 0.2948453426361084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 793 -0.0004115011543035507</internalNodes>
          <leafValues>-0.246857687830925 0.13371127843856812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.002264728769659996</internalNodes>
          <leafValues>0.06933397799730301 -0.37681543827056885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 608 -0.0035443203523755074</internalNodes>
          <leafValues>0.47391852736473083 -0.06113529950380325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 -0.014316767454147339</internalNodes>
          <leafValues>0.12978185713291168 -0.21096797287464142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.002002948895096779</internalNodes>
          <leafValues>-0.12754586338996887 0.2145800143480301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 670 -0.03315422311425209</internalNodes>
          <leafValues>-0.43018022179603577 0.06663121283054352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.007325753569602966</internalNodes>
          <leafValues>-0.2579711377620697 0.10682298988103867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 568 0.0002552419900894165</internalNodes>
          <leafValues>-0.2045557200908661 0.14726375043392181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.271199107170105</internalNodes>
          <leafValues>-0.6784175038337708 0.041237421333789825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.0016273390501737595</internalNodes>
          <leafValues>-0.3104645013809204 0.09612070769071579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 649 -0.000512540340423584</internalNodes>
          <leafValues>-0.27411195635795593 0.10073684900999069</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 673 -0.05907979607582092</internalNodes>
          <leafValues>0.22831203043460846 -0.12726806104183197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 764 -0.036378324031829834</internalNodes>
          <leafValues>0.5146534442901611 -0.05677971988916397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.003386266529560089</internalNodes>
          <leafValues>0.1863989531993866 -0.14409159123897552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0483478307723999</internalNodes>
          <leafValues>0.1410680115222931 -0.171735018491745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.02322542667388916</internalNodes>
          <leafValues>-0.06917078793048859 0.3616301715373993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 725 -0.04678086191415787</internalNodes>
          <leafValues>-0.534224271774292 0.05568079650402069</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 0.00480642169713974</internalNodes>
          <leafValues>-0.16686928272247314 0.14242617785930634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 690 -0.016444265842437744</internalNodes>
          <leafValues>0.3613750636577606 -0.07770460098981857</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.00960952416062355</internalNodes>
          <leafValues>0.38599562644958496 -0.07380462437868118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 -0.0024071820080280304</internalNodes>
          <leafValues>0.13993601500988007 -0.19899307191371918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.019845876842737198</internalNodes>
          <leafValues>-0.04827858880162239 0.6573049426078796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 635 -0.040622226893901825</internalNodes>
          <leafValues>-0.7165027856826782 0.04305732250213623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 636 0.002759605646133423</internalNodes>
          <leafValues>-0.08764893561601639 0.30086126923561096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 0.017977386713027954</internalNodes>
          <leafValues>0.09037929773330688 -0.3178223669528961</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 612 0.02801460027694702</internalNodes>
          <leafValues>-0.05379181727766991 0.6122886538505554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 778 0.0025383103638887405</internalNodes>
          <leafValues>0.07655561715364456 -0.3896278440952301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.05127418041229248</internalNodes>
          <leafValues>0.03162383288145065 -0.6698341369628906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 0.008534081280231476</internalNodes>
          <leafValues>-0.06441216915845871 0.4181354343891144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 -0.0008293241262435913</internalNodes>
          <leafValues>0.12588940560817719 -0.25789350271224976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 643 -0.005671858787536621</internalNodes>
          <leafValues>-0.305593878030777 0.08588564395904541</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 812 -0.002112824469804764</internalNodes>
          <leafValues>-0.3219795823097229 0.08163128793239594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.05986541509628296</internalNodes>
          <leafValues>0.19170141220092773 -0.1355813443660736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.03808364272117615</internalNodes>
          <leafValues>-0.0748908668756485 0.41180410981178284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 503 -0.05896367132663727</internalNodes>
          <leafValues>-0.5556661486625671 0.04631849005818367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 537 -0.10787169635295868</internalNodes>
          <leafValues>-0.824313223361969 0.021666675806045532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 627 -0.008532010018825531</internalNodes>
          <leafValues>-0.4919268488883972 0.03656362369656563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.007113795727491379</internalNodes>
          <leafValues>0.268276184797287 -0.08859701454639435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 707 -0.00029293447732925415</internalNodes>
          <leafValues>0.16096720099449158 -0.13204681873321533</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-0.996405303478241</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 89 -0.14648079872131348</internalNodes>
          <leafValues>0.4089912176132202 -0.19900187849998474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 0.19163250923156738</internalNodes>
          <leafValues>-0.2141381800174713 0.3113229274749756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.0137786865234375</internalNodes>
          <leafValues>-0.34628161787986755 0.10767350345849991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 490 0.0005362406373023987</internalNodes>
          <leafValues>-0.18962879478931427 0.16808459162712097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.001344677060842514</internalNodes>
          <leafValues>0.05751984938979149 -0.3337611258029938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.15063133835792542</internalNodes>
          <leafValues>-0.6209926605224609 0.05961263179779053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.2203894853591919</internalNodes>
          <leafValues>0.04894274100661278 -0.6291009187698364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.0037568043917417526</internalNodes>
          <leafValues>0.05369427427649498 -0.5285245776176453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.0009459629654884338</internalNodes>
          <leafValues>0.11877568811178207 -0.24076297879219055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 647 0.0038456860929727554</internalNodes>
          <leafValues>-0.04527862370014191 0.5971115231513977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.032581627368927</internalNodes>
          <leafValues>-0.04013063758611679 0.7586396336555481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.0011258856393396854</internalNodes>
          <leafValues>-0.42248520255088806 0.07034585624933243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 572 -0.0011654598638415337</internalNodes>
          <leafValues>-0.40686658024787903 0.07372601330280304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.16196975111961365</internalNodes>
          <leafValues>-0.797965943813324 0.03468925505876541</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.027105703949928284</internalNodes>
          <leafValues>0.2130558043718338 -0.1357630491256714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.003760993480682373</internalNodes>
          <leafValues>-0.10397317260503769 0.3151102662086487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 -0.017225783318281174</internalNodes>
          <leafValues>0.41766446828842163 -0.05781715735793114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 -0.012663617730140686</internalNodes>
          <leafValues>0.07573036849498749 -0.336503803730011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.001897868700325489</internalNodes>
          <leafValues>0.05620273947715759 -0.40034791827201843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.004249099642038345</internalNodes>
          <leafValues>-0.08902860432863235 0.28441447019577026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.462161123752594</internalNodes>
          <leafValues>-0.7382346987724304 0.03203928470611572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 631 -0.0025640837848186493</internalNodes>
          <leafValues>0.29998448491096497 -0.08783409744501114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 499 -0.0072228312492370605</internalNodes>
          <leafValues>-0.7705423831939697 0.027832357212901115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.014650974422693253</internalNodes>
          <leafValues>0.33209899067878723 -0.08065812289714813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.021193966269493103</internalNodes>
          <leafValues>0.25024744868278503 -0.09389970451593399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.043176740407943726</internalNodes>
          <leafValues>0.16012591123580933 -0.18082153797149658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.06458921730518341</internalNodes>
          <leafValues>-0.705961287021637 0.02554314397275448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 507 0.0037445351481437683</internalNodes>
          <leafValues>-0.10055635869503021 0.2922289967536926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 802 -0.00037908274680376053</internalNodes>
          <leafValues>-0.25316935777664185 0.09866070747375488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 0.0059248581528663635</internalNodes>
          <leafValues>-0.0749640241265297 0.3695089817047119</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 799 0.0011826381087303162</internalNodes>
          <leafValues>0.13606809079647064 -0.187190443277359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 0.10243473947048187</internalNodes>
          <leafValues>0.03619546443223953 -0.5810083746910095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 472 0.0015691760927438736</internalNodes>
          <leafValues>-0.1111469492316246 0.23382624983787537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.00161052867770195</internalNodes>
          <leafValues>0.10568784922361374 -0.22695906460285187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 477 -0.0057234615087509155</internalNodes>
          <leafValues>0.3541666567325592 -0.07439395040273666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 692 0.018814578652381897</internalNodes>
          <leafValues>-0.06507560610771179 0.35497790575027466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 722 -0.02917972207069397</internalNodes>
          <leafValues>0.2749873697757721 -0.10936399549245834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 623 -0.004993766080588102</internalNodes>
          <leafValues>-0.7847728133201599 0.03643897548317909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 617 0.0011770576238632202</internalNodes>
          <leafValues>-0.17352521419525146 0.1338660567998886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 536 -0.0070303212851285934</internalNodes>
          <leafValues>-0.3576563894748688 0.07947938144207001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.051956906914711</internalNodes>
          <leafValues>-0.5096595883369446 0.04724300652742386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.03667953610420227</internalNodes>
          <leafValues>0.16156932711601257 -0.1632898449897766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 518 -0.003860410302877426</internalNodes>
          <leafValues>0.29002082347869873 -0.09647506475448608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.0007806508801877499</internalNodes>
          <leafValues>-0.28280332684516907 0.07983901351690292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 509 -0.19023451209068298</internalNodes>
          <leafValues>0.49419426918029785 -0.0482698529958725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.0006702560931444168</internalNodes>
          <leafValues>0.08456487953662872 -0.33779266476631165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.053776636719703674</internalNodes>
          <leafValues>0.31266719102859497 -0.0796462669968605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 542 -0.006365075707435608</internalNodes>
          <leafValues>-0.27074378728866577 0.08960060775279999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 547 0.010176599025726318</internalNodes>
          <leafValues>-0.10305599868297577 0.2731402516365051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 605 0.02783457189798355</internalNodes>
          <leafValues>0.07672134786844254 -0.3273420035839081</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.0048638880252838135</internalNodes>
          <leafValues>0.08235372602939606 -0.3153870403766632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 -0.009501397609710693</internalNodes>
          <leafValues>0.16548579931259155 -0.135496586561203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 529 -0.020664406940340996</internalNodes>
          <leafValues>-0.5771387219429016 0.04132992774248123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 539 -0.007979068905115128</internalNodes>
          <leafValues>0.5659096240997314 -0.04929644986987114</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.0155563354492188</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 93 -0.04189491271972656</internalNodes>
          <leafValues>0.37198564410209656 -0.2016238123178482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.05590984225273132</internalNodes>
          <leafValues>0.19119511544704437 -0.2377103865146637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 735 -0.0020996425300836563</internalNodes>
          <leafValues>-0.3695959746837616 0.08273300528526306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 545 0.02237357199192047</internalNodes>
          <leafValues>-0.05215667560696602 0.48581066727638245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 532 -0.024112194776535034</internalNodes>
          <leafValues>0.10706739872694016 -0.329541951417923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 668 -0.0026653893291950226</internalNodes>
          <leafValues>0.2984673082828522 -0.09929481893777847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 738 0.024165883660316467</internalNodes>
          <leafValues>-0.18931183218955994 0.17564937472343445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.0024861320853233337</internalNodes>
          <leafValues>-0.07249688357114792 0.2580537796020508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.0023005064576864243</internalNodes>
          <leafValues>-0.4003252387046814 0.04367922991514206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 551 0.01587490737438202</internalNodes>
          <leafValues>-0.03756913170218468 0.5338687896728516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.0011123865842819214</internalNodes>
          <leafValues>-0.1737210601568222 0.16358961164951324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.004980901256203651</internalNodes>
          <leafValues>-0.5069059729576111 0.06704773753881454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 755 0.004181787371635437</internalNodes>
          <leafValues>-0.12238837033510208 0.24314959347248077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 794 0.0005351286381483078</internalNodes>
          <leafValues>0.09540557861328125 -0.30062055587768555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 528 -0.0036694705486297607</internalNodes>
          <leafValues>0.10704183578491211 -0.23647016286849976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.0044458527117967606</internalNodes>
          <leafValues>0.31922703981399536 -0.0743493139743805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.10273192822933197</internalNodes>
          <leafValues>-0.03958110138773918 0.6407474875450134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.0021173059940338135</internalNodes>
          <leafValues>0.1036454290151596 -0.28853312134742737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.0023052357137203217</internalNodes>
          <leafValues>-0.11061728000640869 0.2612893879413605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 698 0.0032737888395786285</internalNodes>
          <leafValues>-0.07656413316726685 0.32723626494407654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 0.0007985448464751244</internalNodes>
          <leafValues>0.08090434223413467 -0.3346124291419983</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.011745793744921684</internalNodes>
          <leafValues>-0.5468823909759521 0.04297245666384697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 785 -0.012576572597026825</internalNodes>
          <leafValues>0.32351046800613403 -0.07629058510065079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 0.0017215805128216743</internalNodes>
          <leafValues>0.07036994397640228 -0.4042693078517914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 666 -0.007912281900644302</internalNodes>
          <leafValues>-0.3517511188983917 0.05817143991589546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 -0.017636876553297043</internalNodes>
          <leafValues>-0.45524245500564575 0.05451313778758049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.024350136518478394</internalNodes>
          <leafValues>-0.11589917540550232 0.21398086845874786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.005723881535232067</internalNodes>
          <leafValues>0.03630911931395531 -0.704511821269989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 663 -0.003451187163591385</internalNodes>
          <leafValues>0.2206144630908966 -0.10354673117399216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.006019949913024902</internalNodes>
          <leafValues>0.18000969290733337 -0.1164860799908638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 782 -0.00210689939558506</internalNodes>
          <leafValues>-0.3812202215194702 0.08063020557165146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.048841752111911774</internalNodes>
          <leafValues>-0.3783935308456421 0.0568314865231514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 0.0031576156616210938</internalNodes>
          <leafValues>-0.09359810501337051 0.29433387517929077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 0.006135929375886917</internalNodes>
          <leafValues>-0.06832384318113327 0.2974222004413605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 -0.0028394758701324463</internalNodes>
          <leafValues>0.12507253885269165 -0.2102692425251007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.0028080828487873077</internalNodes>
          <leafValues>-0.10900863260030746 0.22681178152561188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.16852352023124695</internalNodes>
          <leafValues>0.04155609384179115 -0.608302116394043</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 603 -0.001749090850353241</internalNodes>
          <leafValues>0.11960192769765854 -0.17940305173397064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.00041732843965291977</internalNodes>
          <leafValues>-0.2503845691680908 0.08848366141319275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.19708149135112762</internalNodes>
          <leafValues>-0.8894681334495544 0.021701660007238388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 732 -0.01713734120130539</internalNodes>
          <leafValues>0.3484525978565216 -0.08195584267377853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.011978031136095524</internalNodes>
          <leafValues>-0.7729721069335938 0.02980395406484604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 -0.1289301961660385</internalNodes>
          <leafValues>-0.5906067490577698 0.03379190340638161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.0034510567784309387</internalNodes>
          <leafValues>0.20101071894168854 -0.11192893236875534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.016775771975517273</internalNodes>
          <leafValues>0.07494554668664932 -0.3254897892475128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.006500024348497391</internalNodes>
          <leafValues>0.16524702310562134 -0.1289355605840683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.0029527731239795685</internalNodes>
          <leafValues>-0.07967235893011093 0.3075675964355469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 -0.04790760949254036</internalNodes>
          <leafValues>0.8014212846755981 -0.022935990244150162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 497 0.004173416644334793</internalNodes>
          <leafValues>0.03894380107522011 -0.6430520415306091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.0007877908647060394</internalNodes>
          <leafValues>0.25490087270736694 -0.10066694766283035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 805 -0.0028945421800017357</internalNodes>
          <leafValues>-0.32688167691230774 0.07164336740970612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.06951971352100372</internalNodes>
          <leafValues>-0.7363570928573608 0.02415846288204193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 628 -0.011223852634429932</internalNodes>
          <leafValues>0.09956716001033783 -0.19891734421253204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 607 -0.0027643386274576187</internalNodes>
          <leafValues>0.24026672542095184 -0.13465851545333862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 512 0.03201788663864136</internalNodes>
          <leafValues>-0.04639630764722824 0.45308437943458557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 -0.005809612572193146</internalNodes>
          <leafValues>0.21755297482013702 -0.11941146850585938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.002331480383872986</internalNodes>
          <leafValues>0.06013420224189758 -0.3198440670967102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 762 -0.005617298185825348</internalNodes>
          <leafValues>0.16104696691036224 -0.13316312432289124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 0.0014595314860343933</internalNodes>
          <leafValues>-0.12271608412265778 0.1771475225687027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.017391031607985497</internalNodes>
          <leafValues>-0.6067327857017517 0.0388934500515461</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 585 -0.043719977140426636</internalNodes>
          <leafValues>-0.3775041997432709 0.05939258262515068</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>58</maxWeakCount>
      <stageThreshold>-0.953437089920044</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 66 -0.048091620206832886</internalNodes>
          <leafValues>0.35487404465675354 -0.1380387246608734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 630 0.15265971422195435</internalNodes>
          <leafValues>-0.23989716172218323 0.20095497369766235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 510 -0.01178070530295372</internalNodes>
          <leafValues>0.32349056005477905 -0.11158809065818787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.20000410079956055</internalNodes>
          <leafValues>0.19244718551635742 -0.15416721999645233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 729 0.012822285294532776</internalNodes>
          <leafValues>-0.11194989085197449 0.33194124698638916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0042235106229782104</internalNodes>
          <leafValues>-0.12018789350986481 0.2910240888595581</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 795 0.0007742615416646004</internalNodes>
          <leafValues>0.12436942756175995 -0.36632975935935974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 0.03630121797323227</internalNodes>
          <leafValues>-0.07594864070415497 0.6422451138496399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 795 -0.0004994077607989311</internalNodes>
          <leafValues>-0.3267963230609894 0.13001391291618347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.03765031695365906</internalNodes>
          <leafValues>0.2729944884777069 -0.11219652742147446</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.38128867745399475</internalNodes>
          <leafValues>-0.833818793296814 0.048362672328948975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.0048965830355882645</internalNodes>
          <leafValues>0.4051531255245209 -0.0823652446269989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.0383935384452343</internalNodes>
          <leafValues>0.5311568379402161 -0.023030541837215424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.008802074939012527</internalNodes>
          <leafValues>-0.5078608393669128 0.04282068833708763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 652 -0.0030176211148500443</internalNodes>
          <leafValues>0.22321045398712158 -0.0999588668346405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 -0.0032114628702402115</internalNodes>
          <leafValues>-0.2140004187822342 0.10502761602401733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 0.009951181709766388</internalNodes>
          <leafValues>0.0640777125954628 -0.44115692377090454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.3718435764312744</internalNodes>
          <leafValues>-0.46532636880874634 0.05143363028764725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.07270495593547821</internalNodes>
          <leafValues>0.1879805475473404 -0.1254405677318573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 0.02228870987892151</internalNodes>
          <leafValues>-0.04888950288295746 0.6192784309387207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 -0.01758394204080105</internalNodes>
          <leafValues>0.673588752746582 -0.02418268285691738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 493 7.049180567264557e-05</internalNodes>
          <leafValues>-0.16599158942699432 0.15531650185585022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.004294965416193008</internalNodes>
          <leafValues>-0.2923014760017395 0.09027384966611862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 768 0.003219436854124069</internalNodes>
          <leafValues>-0.08451820909976959 0.24286875128746033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.0009022187441587448</internalNodes>
          <leafValues>-0.27777937054634094 0.08284313231706619</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.06092362105846405</internalNodes>
          <leafValues>-0.6084898710250854 0.03644414246082306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 -0.027264200150966644</internalNodes>
          <leafValues>0.5044739246368408 -0.04537447914481163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.029183432459831238</internalNodes>
          <leafValues>0.061423469334840775 -0.40304791927337646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 -0.0014201216399669647</internalNodes>
          <leafValues>0.15931780636310577 -0.15007458627223969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 770 -0.002189110964536667</internalNodes>
          <leafValues>0.1889830082654953 -0.10826682299375534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.001363225281238556</internalNodes>
          <leafValues>0.08103000372648239 -0.250936895608902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 719 0.008283339440822601</internalNodes>
          <leafValues>-0.09878233820199966 0.20980599522590637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 0.011576289311051369</internalNodes>
          <leafValues>0.029878994449973106 -0.7591347694396973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 -0.0008216798305511475</internalNodes>
          <leafValues>0.11988430470228195 -0.15790300071239471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.008531585335731506</internalNodes>
          <leafValues>-0.08006996661424637 0.28256499767303467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 -0.0011335983872413635</internalNodes>
          <leafValues>0.11687222123146057 -0.2017449289560318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 0.037346333265304565</internalNodes>
          <leafValues>0.050060857087373734 -0.5098859071731567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.36089831590652466</internalNodes>
          <leafValues>-0.5333794951438904 0.03556974232196808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 629 0.25734302401542664</internalNodes>
          <leafValues>0.028855834156274796 -0.6185024380683899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.0026778969913721085</internalNodes>
          <leafValues>0.06688135862350464 -0.3083825707435608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.004091702401638031</internalNodes>
          <leafValues>-0.3002871870994568 0.08224891126155853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.1739955097436905</internalNodes>
          <leafValues>-0.9248886704444885 0.01905232109129429</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.049552127718925476</internalNodes>
          <leafValues>-0.501905083656311 0.03736057132482529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0017959382385015488</internalNodes>
          <leafValues>-0.09088478237390518 0.22412706911563873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 773 -0.008274994790554047</internalNodes>
          <leafValues>-0.3358260691165924 0.06717240065336227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 -0.0036467742174863815</internalNodes>
          <leafValues>-0.2803748548030853 0.0716608539223671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.0020790845155715942</internalNodes>
          <leafValues>0.09427215903997421 -0.21163445711135864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.002130359411239624</internalNodes>
          <leafValues>-0.21684981882572174 0.09379971027374268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0007278714329004288</internalNodes>
          <leafValues>-0.08491001278162003 0.272732138633728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.10714198648929596</internalNodes>
          <leafValues>-0.019016288220882416 0.910594642162323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.03553640842437744</internalNodes>
          <leafValues>0.1576656550168991 -0.12116415053606033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 691 0.004859093576669693</internalNodes>
          <leafValues>0.03852037712931633 -0.49989238381385803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.06200730800628662</internalNodes>
          <leafValues>0.030992183834314346 -0.6787142753601074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 0.012732669711112976</internalNodes>
          <leafValues>-0.04263447970151901 0.6136563420295715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 0.00441402941942215</internalNodes>
          <leafValues>-0.06320007890462875 0.2912830412387848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.0036457255482673645</internalNodes>
          <leafValues>0.21010108292102814 -0.11294515430927277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 781 -0.0010895016603171825</internalNodes>
          <leafValues>-0.29782065749168396 0.06980883330106735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 -0.06534847617149353</internalNodes>
          <leafValues>0.26356932520866394 -0.08004221320152283</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-0.9199730157852173</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 695 0.035966575145721436</internalNodes>
          <leafValues>-0.22622345387935638 0.286689430475235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 803 -0.001853104680776596</internalNodes>
          <leafValues>-0.3296111226081848 0.10248854011297226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 681 -0.002669474110007286</internalNodes>
          <leafValues>0.3606397807598114 -0.0666937306523323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 679 0.0025838948786258698</internalNodes>
          <leafValues>-0.14679399132728577 0.2771050035953522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.09082983434200287</internalNodes>
          <leafValues>0.2265079915523529 -0.1455284059047699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.002470318228006363</internalNodes>
          <leafValues>-0.35245072841644287 0.05817708745598793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.0026313886046409607</internalNodes>
          <leafValues>0.09717897325754166 -0.3930695652961731</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 -0.004904158413410187</internalNodes>
          <leafValues>0.1371314525604248 -0.1989465206861496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 0.00933564268052578</internalNodes>
          <leafValues>-0.00908660888671875 0.7807929515838623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.0333133190870285</internalNodes>
          <leafValues>0.22279410064220428 -0.13354426622390747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.002276808023452759</internalNodes>
          <leafValues>0.1081789880990982 -0.24304325878620148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.0051885731518268585</internalNodes>
          <leafValues>0.4156210422515869 -0.07617126405239105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 815 -0.0012561213225126266</internalNodes>
          <leafValues>-0.26912975311279297 0.11685097962617874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 -0.07223229110240936</internalNodes>
          <leafValues>-0.5973188877105713 0.030095266178250313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 640 0.002674901857972145</internalNodes>
          <leafValues>-0.07354606688022614 0.27777549624443054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 637 0.036347612738609314</internalNodes>
          <leafValues>0.050975460559129715 -0.4598255753517151</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.0016706548631191254</internalNodes>
          <leafValues>-0.20370693504810333 0.10902383923530579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 -0.010713325813412666</internalNodes>
          <leafValues>0.5887170433998108 -0.043512169271707535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.1306210458278656</internalNodes>
          <leafValues>-0.5065401196479797 0.05735054239630699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 564 -0.00019908463582396507</internalNodes>
          <leafValues>-0.23478594422340393 0.08658411353826523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.001718803308904171</internalNodes>
          <leafValues>0.07105545699596405 -0.31391027569770813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.2045738697052002</internalNodes>
          <leafValues>-0.5846522450447083 0.03488744795322418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 0.008016349747776985</internalNodes>
          <leafValues>0.03475426509976387 -0.5547306537628174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 0.0021879225969314575</internalNodes>
          <leafValues>-0.07105451822280884 0.32981619238853455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -0.07464507222175598</internalNodes>
          <leafValues>-0.522443413734436 0.034634046256542206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.0641731470823288</internalNodes>
          <leafValues>0.233723446726799 -0.10632433742284775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.03218139708042145</internalNodes>
          <leafValues>-0.05222323164343834 0.4256395697593689</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 -0.004393003880977631</internalNodes>
          <leafValues>0.15501795709133148 -0.14690886437892914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 559 3.6150217056274414e-05</internalNodes>
          <leafValues>-0.1460510492324829 0.14019902050495148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 0.04696299135684967</internalNodes>
          <leafValues>0.06232433021068573 -0.33338773250579834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.014702435582876205</internalNodes>
          <leafValues>-0.061725687235593796 0.4051482379436493</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.16600486636161804</internalNodes>
          <leafValues>-0.9525103569030762 0.026109961792826653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 0.002270188182592392</internalNodes>
          <leafValues>0.057958412915468216 -0.3617325723171234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.003791535273194313</internalNodes>
          <leafValues>-0.049041155725717545 0.4613898694515228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.001470757182687521</internalNodes>
          <leafValues>-0.4185847342014313 0.060451868921518326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0013731066137552261</internalNodes>
          <leafValues>-0.33827903866767883 0.06776271015405655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.0017038099467754364</internalNodes>
          <leafValues>0.22903762757778168 -0.08582276850938797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.0012584663927555084</internalNodes>
          <leafValues>-0.0958155170083046 0.22428016364574432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.025850385427474976</internalNodes>
          <leafValues>0.21072827279567719 -0.123636893928051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 0.026648446917533875</internalNodes>
          <leafValues>0.05428691208362579 -0.45665526390075684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.011748753488063812</internalNodes>
          <leafValues>-0.10051155090332031 0.22204476594924927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 716 -0.014667555689811707</internalNodes>
          <leafValues>0.19082248210906982 -0.1322675347328186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 775 -0.009741038084030151</internalNodes>
          <leafValues>0.3425195515155792 -0.07123982906341553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 801 0.0011827806010842323</internalNodes>
          <leafValues>0.06475522369146347 -0.35196366906166077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 563 -0.05137447267770767</internalNodes>
          <leafValues>0.42279666662216187 -0.05215468630194664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 571 7.651187479496002e-05</internalNodes>
          <leafValues>-0.1587447226047516 0.14100457727909088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 0.006708674132823944</internalNodes>
          <leafValues>0.07319963723421097 -0.291543573141098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 -0.02284843474626541</internalNodes>
          <leafValues>0.425085186958313 -0.048284031450748444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 543 0.0011365488171577454</internalNodes>
          <leafValues>-0.08178052306175232 0.24590301513671875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 550 0.002291116863489151</internalNodes>
          <leafValues>0.06882520765066147 -0.28428933024406433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 811 -0.0004378845915198326</internalNodes>
          <leafValues>-0.22915108501911163 0.08074329793453217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.001225065439939499</internalNodes>
          <leafValues>0.09100040048360825 -0.19924911856651306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.05455222725868225</internalNodes>
          <leafValues>-0.5041457414627075 0.035072822123765945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 814 -0.0003647138364613056</internalNodes>
          <leafValues>-0.24887003004550934 0.08023148775100708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 642 0.0008506104350090027</internalNodes>
          <leafValues>-0.09873232990503311 0.18598094582557678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 648 -0.0018535088747739792</internalNodes>
          <leafValues>0.24714966118335724 -0.10731744766235352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 0.00019991397857666016</internalNodes>
          <leafValues>0.10254979133605957 -0.22503527998924255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 577 -0.07086178660392761</internalNodes>
          <leafValues>-0.6004757285118103 0.030616525560617447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 0.014290839433670044</internalNodes>
          <leafValues>-0.044845979660749435 0.5041729211807251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 -0.003520093858242035</internalNodes>
          <leafValues>0.2048071324825287 -0.09884344041347504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 674 0.0022780373692512512</internalNodes>
          <leafValues>-0.09814668446779251 0.20377816259860992</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>62</maxWeakCount>
      <stageThreshold>-0.8131435513496399</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 28 -0.24270418286323547</internalNodes>
          <leafValues>0.3252747356891632 -0.10267579555511475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 565 -0.013408936560153961</internalNodes>
          <leafValues>0.2589457929134369 -0.1430121809244156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.0009890925139188766</internalNodes>
          <leafValues>-0.24680955708026886 0.1306234747171402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 0.00023618154227733612</internalNodes>
          <leafValues>-0.21784840524196625 0.14217589795589447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.011339105665683746</internalNodes>
          <leafValues>0.18029911816120148 -0.16773337125778198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.0010109897702932358</internalNodes>
          <leafValues>0.14621879160404205 -0.257675439119339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.00570639967918396</internalNodes>
          <leafValues>-0.13741528987884521 0.2275327891111374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.2868613600730896</internalNodes>
          <leafValues>-0.619200587272644 0.07835765182971954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 808 0.0006325514987111092</internalNodes>
          <leafValues>0.11157812178134918 -0.22157716751098633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 731 -0.0091838538646698</internalNodes>
          <leafValues>0.3508297801017761 -0.096259206533432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 816 0.0014717895537614822</internalNodes>
          <leafValues>0.09373750537633896 -0.2708023488521576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.0027495883405208588</internalNodes>
          <leafValues>0.22030416131019592 -0.09377088397741318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.00312168151140213</internalNodes>
          <leafValues>-0.08790469169616699 0.26274219155311584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 0.0015068836510181427</internalNodes>
          <leafValues>0.07041246443986893 -0.3236042261123657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.06932783126831055</internalNodes>
          <leafValues>-0.4192773401737213 0.06614532321691513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 -0.2488764226436615</internalNodes>
          <leafValues>-0.6229662895202637 0.034280017018318176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.001240486279129982</internalNodes>
          <leafValues>-0.2370627224445343 0.08954669535160065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0007858257740736008</internalNodes>
          <leafValues>0.07237958908081055 -0.25166380405426025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 615 0.00020632799714803696</internalNodes>
          <leafValues>-0.13793256878852844 0.14804939925670624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 -0.004762357100844383</internalNodes>
          <leafValues>-0.26398831605911255 0.074922114610672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 0.00622808001935482</internalNodes>
          <leafValues>-0.04177854210138321 0.4675620496273041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 -0.002186514437198639</internalNodes>
          <leafValues>0.11183284223079681 -0.19215790927410126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.013307813555002213</internalNodes>
          <leafValues>-0.6009334921836853 0.03724830225110054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 621 4.962645471096039e-05</internalNodes>
          <leafValues>-0.16378721594810486 0.11127341538667679</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 645 0.0035762377083301544</internalNodes>
          <leafValues>-0.05903143063187599 0.3328849971294403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 0.003929316997528076</internalNodes>
          <leafValues>0.07004248350858688 -0.3374212980270386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.03258731961250305</internalNodes>
          <leafValues>0.050712257623672485 -0.391217440366745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 604 -0.004312533885240555</internalNodes>
          <leafValues>0.1692592054605484 -0.1184428259730339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.030947089195251465</internalNodes>
          <leafValues>-0.10161799937486649 0.19239966571331024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.019230619072914124</internalNodes>
          <leafValues>-0.04196259006857872 0.5032459497451782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 644 -0.026958346366882324</internalNodes>
          <leafValues>0.146159827709198 -0.1673983633518219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 772 -0.0032888799905776978</internalNodes>
          <leafValues>0.24706034362316132 -0.08574247360229492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.0897742360830307</internalNodes>
          <leafValues>0.16335634887218475 -0.14398035407066345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 -0.11389204859733582</internalNodes>
          <leafValues>-0.45332375168800354 0.04336399957537651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 0.0018323138356208801</internalNodes>
          <leafValues>-0.09412112832069397 0.21922795474529266</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 666 -0.007107045501470566</internalNodes>
          <leafValues>-0.3022332489490509 0.07013996690511703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 0.016778722405433655</internalNodes>
          <leafValues>0.025715982541441917 -0.7199538946151733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 776 0.013628508895635605</internalNodes>
          <leafValues>0.036069054156541824 -0.5244849324226379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 557 0.001944920513778925</internalNodes>
          <leafValues>-0.054006725549697876 0.35500699281692505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 0.015271022915840149</internalNodes>
          <leafValues>0.06751837581396103 -0.3254185616970062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 599 -0.003717992454767227</internalNodes>
          <leafValues>0.28436484932899475 -0.07720816880464554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 756 -0.01574796624481678</internalNodes>
          <leafValues>-0.6287504434585571 0.03446124121546745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 783 -0.00039771758019924164</internalNodes>
          <leafValues>-0.25143373012542725 0.07426079362630844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.001790124922990799</internalNodes>
          <leafValues>0.10717775672674179 -0.1847032606601715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.0068955495953559875</internalNodes>
          <leafValues>0.18356366455554962 -0.10590166598558426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 641 -0.004900453612208366</internalNodes>
          <leafValues>0.3669545650482178 -0.05944155901670456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.0025387033820152283</internalNodes>
          <leafValues>-0.2923140227794647 0.06509153544902802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 709 0.009869769215583801</internalNodes>
          <leafValues>-0.08592608571052551 0.23869386315345764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 589 -0.034801583737134933</internalNodes>
          <leafValues>-0.8143106698989868 0.026057366281747818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.11825630068778992</internalNodes>
          <leafValues>-0.6390569806098938 0.023197876289486885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.000719025731086731</internalNodes>
          <leafValues>-0.20268194377422333 0.08802665770053864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.1634962260723114</internalNodes>
          <leafValues>-0.528760552406311 0.03651871532201767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.02990323305130005</internalNodes>
          <leafValues>0.16014638543128967 -0.155092254281044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 747 0.012936607003211975</internalNodes>
          <leafValues>-0.06866811960935593 0.3391026556491852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.021457064896821976</internalNodes>
          <leafValues>0.5681940913200378 -0.03300625458359718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 0.0018157139420509338</internalNodes>
          <leafValues>-0.1361258327960968 0.14621566236019135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.005836255848407745</internalNodes>
          <leafValues>0.22654171288013458 -0.09770592302083969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 -0.008504793047904968</internalNodes>
          <leafValues>0.15553195774555206 -0.13217793405056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 0.0004107914865016937</internalNodes>
          <leafValues>-0.108343206346035 0.172542005777359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.021903768181800842</internalNodes>
          <leafValues>-0.03510541096329689 0.5548046827316284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 0.015447013080120087</internalNodes>
          <leafValues>0.032295603305101395 -0.6838788986206055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.048427779227495193</internalNodes>
          <leafValues>-0.6997408270835876 0.01820758916437626</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-0.8532902598381042</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 149 -0.044692203402519226</internalNodes>
          <leafValues>0.2540164887905121 -0.14056938886642456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.1969415843486786</internalNodes>
          <leafValues>0.1579635590314865 -0.17213022708892822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.0036778198555111885</internalNodes>
          <leafValues>-0.3760617673397064 0.07236650586128235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 0.13132022321224213</internalNodes>
          <leafValues>0.043830327689647675 -0.6393320560455322</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.002861984074115753</internalNodes>
          <leafValues>-0.15828286111354828 0.15747332572937012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 -0.0027602240443229675</internalNodes>
          <leafValues>0.44458842277526855 -0.07247750461101532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 662 0.046467140316963196</internalNodes>
          <leafValues>-0.14147089421749115 0.15563584864139557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 693 -0.0011154087260365486</internalNodes>
          <leafValues>0.23517560958862305 -0.08242049068212509</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.012856759130954742</internalNodes>
          <leafValues>-0.07223425805568695 0.4656098186969757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.015152990818023682</internalNodes>
          <leafValues>0.10026104003190994 -0.25102943181991577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.03190828859806061</internalNodes>
          <leafValues>0.21695463359355927 -0.11981284618377686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.005241744220256805</internalNodes>
          <leafValues>-0.11396794766187668 0.21292594075202942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 0.009534422308206558</internalNodes>
          <leafValues>-0.02965167723596096 0.6062601208686829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 797 -0.0008445167914032936</internalNodes>
          <leafValues>-0.28178319334983826 0.08794333785772324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.005593307316303253</internalNodes>
          <leafValues>0.11220694333314896 -0.17500244081020355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.07179765403270721</internalNodes>
          <leafValues>-0.5335959196090698 0.025018619373440742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 -0.0038297101855278015</internalNodes>
          <leafValues>0.3667047619819641 -0.05658792331814766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.002589115872979164</internalNodes>
          <leafValues>-0.27127519249916077 0.08192052692174911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.004889994859695435</internalNodes>
          <leafValues>0.18726122379302979 -0.11120925098657608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 627 -0.001095181331038475</internalNodes>
          <leafValues>-0.1931966096162796 0.10761741548776627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 696 0.0006067086942493916</internalNodes>
          <leafValues>-0.09191025793552399 0.2332545816898346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.0026487037539482117</internalNodes>
          <leafValues>0.09965404123067856 -0.23504696786403656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.07917526364326477</internalNodes>
          <leafValues>-0.40910282731056213 0.041895415633916855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 -0.0005362881347537041</internalNodes>
          <leafValues>0.22650551795959473 -0.08375340700149536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.0016795042902231216</internalNodes>
          <leafValues>0.07953760772943497 -0.30191710591316223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 -0.05138181895017624</internalNodes>
          <leafValues>-0.3659222722053528 0.04767473414540291</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.1768331527709961</internalNodes>
          <leafValues>-0.6464534997940063 0.030251728370785713</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 -0.15245181322097778</internalNodes>
          <leafValues>-0.32952216267585754 0.06056981161236763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 -0.0017352327704429626</internalNodes>
          <leafValues>0.10428465157747269 -0.18993858993053436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 535 -0.004478286951780319</internalNodes>
          <leafValues>0.26802223920822144 -0.07964341342449188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 534 0.0012901946902275085</internalNodes>
          <leafValues>-0.10066113620996475 0.17092107236385345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.00693725747987628</internalNodes>
          <leafValues>-0.8499691486358643 0.02381194941699505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 0.03469231724739075</internalNodes>
          <leafValues>-0.08843187242746353 0.20628593862056732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 618 3.2038893550634384e-05</internalNodes>
          <leafValues>-0.1777980774641037 0.11206666380167007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 -0.0003792326897382736</internalNodes>
          <leafValues>0.12021459639072418 -0.18137386441230774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 743 -0.0014100950211286545</internalNodes>
          <leafValues>0.2214970588684082 -0.08023478835821152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 495 0.0011189403012394905</internalNodes>
          <leafValues>0.058992572128772736 -0.32752519845962524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.014975527301430702</internalNodes>
          <leafValues>0.4187055230140686 -0.04837661236524582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 -0.013917472213506699</internalNodes>
          <leafValues>0.4392898976802826 -0.04275931417942047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 724 -0.027550559490919113</internalNodes>
          <leafValues>-0.32173314690589905 0.05547264590859413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.008301964960992336</internalNodes>
          <leafValues>-0.5991754531860352 0.024778248742222786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 749 -0.0012185648083686829</internalNodes>
          <leafValues>0.1529652327299118 -0.11046643555164337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 784 -0.013227537274360657</internalNodes>
          <leafValues>0.3377796709537506 -0.050239820033311844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 810 0.0016671493649482727</internalNodes>
          <leafValues>0.07440715283155441 -0.22714155912399292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 -0.0005327202379703522</internalNodes>
          <leafValues>0.17918483912944794 -0.09509345144033432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.09086258709430695</internalNodes>
          <leafValues>0.022785115987062454 -0.7650083899497986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.056376174092292786</internalNodes>
          <leafValues>0.14961351454257965 -0.12231524288654327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.17665642499923706</internalNodes>
          <leafValues>0.6042681336402893 -0.0317741259932518</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.002208918333053589</internalNodes>
          <leafValues>-0.05318698287010193 0.34184643626213074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.03354089707136154</internalNodes>
          <leafValues>-0.03802943974733353 0.49403852224349976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.0017094826325774193</internalNodes>
          <leafValues>0.06354926526546478 -0.31399771571159363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 500 -0.033028826117515564</internalNodes>
          <leafValues>0.37825796008110046 -0.04795023053884506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 -0.0007399227470159531</internalNodes>
          <leafValues>-0.19052262604236603 0.09266198426485062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 -0.0015758965164422989</internalNodes>
          <leafValues>0.15525008738040924 -0.10903652757406235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 515 -0.03260292112827301</internalNodes>
          <leafValues>-0.3153853118419647 0.05666223168373108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 767 -0.002623705193400383</internalNodes>
          <leafValues>0.21029701828956604 -0.08312210440635681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 804 -0.000677816104143858</internalNodes>
          <leafValues>-0.27875757217407227 0.06063288450241089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 723 -0.0012039095163345337</internalNodes>
          <leafValues>0.16982509195804596 -0.0966787040233612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 683 -0.0033098384737968445</internalNodes>
          <leafValues>-0.2881610095500946 0.0642763152718544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 718 -0.011206787079572678</internalNodes>
          <leafValues>0.5176210999488831 -0.03713767230510712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.04753541946411133</internalNodes>
          <leafValues>-0.29590630531311035 0.06222796440124512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.0029038190841674805</internalNodes>
          <leafValues>0.10116424411535263 -0.17998820543289185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.0020115673542022705</internalNodes>
          <leafValues>-0.056669410318136215 0.3283132314682007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.0038658231496810913</internalNodes>
          <leafValues>0.11726028472185135 -0.14062027633190155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 730 0.02216796576976776</internalNodes>
          <leafValues>-0.05622633919119835 0.30709129571914673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.000550480093806982</internalNodes>
          <leafValues>-0.0774037167429924 0.2202274352312088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.001610265113413334</internalNodes>
          <leafValues>-0.4949585199356079 0.035791605710983276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 556 0.0007175430655479431</internalNodes>
          <leafValues>-0.10423514246940613 0.15907350182533264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.008125528693199158</internalNodes>
          <leafValues>0.16078904271125793 -0.121460922062397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.4064290523529053</internalNodes>
          <leafValues>-0.6710030436515808 0.02411218173801899</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 -0.014878211542963982</internalNodes>
          <leafValues>0.6223754286766052 -0.029044192284345627</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-0.9183544516563416</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 432 -0.12561684846878052</internalNodes>
          <leafValues>0.29361701011657715 -0.08080155402421951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 0.003949947655200958</internalNodes>
          <leafValues>-0.22939255833625793 0.10580938309431076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.0015165023505687714</internalNodes>
          <leafValues>0.2387632131576538 -0.11355050653219223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 -0.06195906549692154</internalNodes>
          <leafValues>-0.45300668478012085 0.05271926149725914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 0.045534923672676086</internalNodes>
          <leafValues>0.03218774497509003 -0.6622350215911865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 651 0.00881040096282959</internalNodes>
          <leafValues>-0.08414258062839508 0.26073819398880005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.0860658809542656</internalNodes>
          <leafValues>-0.6273375153541565 0.018067311495542526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 660 5.043577402830124e-05</internalNodes>
          <leafValues>-0.17450985312461853 0.10606171190738678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.010166898369789124</internalNodes>
          <leafValues>-0.14035533368587494 0.1333528757095337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.08187159895896912</internalNodes>
          <leafValues>0.021952588111162186 -0.6005678176879883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.12895864248275757</internalNodes>
          <leafValues>0.05725093185901642 -0.35252588987350464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.002285955473780632</internalNodes>
          <leafValues>-0.08305778354406357 0.20676657557487488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 699 0.0043947696685791016</internalNodes>
          <leafValues>-0.08810663223266602 0.22725366055965424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.13179267942905426</internalNodes>
          <leafValues>0.23575717210769653 -0.08307048678398132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 -0.016557559370994568</internalNodes>
          <leafValues>0.25954341888427734 -0.0915578231215477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 622 0.0019381903111934662</internalNodes>
          <leafValues>0.05809415876865387 -0.2642579972743988</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 -0.010244989767670631</internalNodes>
          <leafValues>0.4797823429107666 -0.03841063007712364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.0021695028990507126</internalNodes>
          <leafValues>-0.24972766637802124 0.07484770566225052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 0.03989371657371521</internalNodes>
          <leafValues>-0.030556650832295418 0.6250095963478088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 -0.027769556269049644</internalNodes>
          <leafValues>-0.6377478837966919 0.04191143065690994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 516 -0.0034760702401399612</internalNodes>
          <leafValues>0.10355889052152634 -0.17265291512012482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.009410113096237183</internalNodes>
          <leafValues>-0.05062992870807648 0.3711700439453125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 798 0.0011308877728879452</internalNodes>
          <leafValues>0.046572763472795486 -0.35483211278915405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.2198309749364853</internalNodes>
          <leafValues>-0.7253462076187134 0.0252905935049057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 -0.002719692885875702</internalNodes>
          <leafValues>0.2154340147972107 -0.0726144015789032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 0.0009811781346797943</internalNodes>
          <leafValues>-0.10805950313806534 0.20162594318389893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.062411487102508545</internalNodes>
          <leafValues>-0.4468979239463806 0.04327243193984032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 736 0.007251586765050888</internalNodes>
          <leafValues>0.04021061956882477 -0.3620869815349579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 0.03794780373573303</internalNodes>
          <leafValues>0.019439764320850372 -0.7726318836212158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.0021291114389896393</internalNodes>
          <leafValues>-0.07204253226518631 0.2682611644268036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.026873983442783356</internalNodes>
          <leafValues>-0.47140777111053467 0.04196712747216225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.10992967337369919</internalNodes>
          <leafValues>-0.8923341035842896 0.011792100965976715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 593 -0.14342334866523743</internalNodes>
          <leafValues>-0.7975892424583435 0.014245610684156418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 561 5.8924779295921326e-05</internalNodes>
          <leafValues>-0.1264350563287735 0.12890155613422394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 0.0001717749983072281</internalNodes>
          <leafValues>-0.16587357223033905 0.11804836243391037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.0011935923248529434</internalNodes>
          <leafValues>0.06686272472143173 -0.27010756731033325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.015301721170544624</internalNodes>
          <leafValues>0.7415148615837097 -0.02272801287472248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 -0.027067840099334717</internalNodes>
          <leafValues>-0.41027379035949707 0.045783285051584244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.0016048997640609741</internalNodes>
          <leafValues>0.09009725600481033 -0.2367514967918396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.016348987817764282</internalNodes>
          <leafValues>-0.059969425201416016 0.3547123074531555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 669 -0.001973683014512062</internalNodes>
          <leafValues>0.19790881872177124 -0.09368377923965454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 0.001791834831237793</internalNodes>
          <leafValues>-0.10861452668905258 0.19399848580360413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 0.009174671024084091</internalNodes>
          <leafValues>0.053415752947330475 -0.48857811093330383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.0017582885921001434</internalNodes>
          <leafValues>-0.21885818243026733 0.07890099287033081</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 655 -0.05395293980836868</internalNodes>
          <leafValues>-0.6083030700683594 0.02489277347922325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 0.0012379852123558521</internalNodes>
          <leafValues>-0.053981903940439224 0.349991112947464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 705 -0.04079122841358185</internalNodes>
          <leafValues>-0.892822265625 0.021309491246938705</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 522 0.07004919648170471</internalNodes>
          <leafValues>0.014352675527334213 -0.8772635459899902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 0.012932516634464264</internalNodes>
          <leafValues>-0.045407865196466446 0.4155147671699524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 646 -0.008686579763889313</internalNodes>
          <leafValues>0.13797247409820557 -0.14242152869701385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.08834533393383026</internalNodes>
          <leafValues>0.18216732144355774 -0.09561216086149216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.00036223791539669037</internalNodes>
          <leafValues>0.09471143037080765 -0.176836758852005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0037903618067502975</internalNodes>
          <leafValues>0.20703183114528656 -0.09775250405073166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 632 -0.0022486690431833267</internalNodes>
          <leafValues>0.20138564705848694 -0.08364201337099075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 0.02913437783718109</internalNodes>
          <leafValues>-0.033033303916454315 0.4897085130214691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.0025811530649662018</internalNodes>
          <leafValues>0.051035162061452866 -0.3135167360305786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.014957387000322342</internalNodes>
          <leafValues>-0.0563933439552784 0.33229923248291016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 734 -0.0010418146848678589</internalNodes>
          <leafValues>-0.32201704382896423 0.057084787636995316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.008032167330384254</internalNodes>
          <leafValues>-0.6999821066856384 0.023105347529053688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 634 0.0022817254066467285</internalNodes>
          <leafValues>-0.08981861919164658 0.20134371519088745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.008272498846054077</internalNodes>
          <leafValues>-0.25758224725723267 0.06567101925611496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 524 0.014904923737049103</internalNodes>
          <leafValues>0.06089121103286743 -0.2797435522079468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 817 0.0005242656916379929</internalNodes>
          <leafValues>0.07952986657619476 -0.24522753059864044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 748 -0.014504507184028625</internalNodes>
          <leafValues>0.15745069086551666 -0.11910808831453323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 0.0013705864548683167</internalNodes>
          <leafValues>-0.10239669680595398 0.16890712082386017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 658 0.0010778158903121948</internalNodes>
          <leafValues>-0.14280274510383606 0.13176028430461884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 494 0.010664895176887512</internalNodes>
          <leafValues>0.08894529938697815 -0.18878203630447388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 806 -0.0011143255978822708</internalNodes>
          <leafValues>-0.18944823741912842 0.08992844820022583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 788 -0.008464444428682327</internalNodes>
          <leafValues>0.3819105327129364 -0.055880412459373474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.008055340498685837</internalNodes>
          <leafValues>0.5073120594024658 -0.030080007389187813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 774 -0.024901557713747025</internalNodes>
          <leafValues>-0.643351674079895 0.02601824887096882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 496 -7.531419396400452e-05</internalNodes>
          <leafValues>-0.16863766312599182 0.09878227859735489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.04884582757949829</internalNodes>
          <leafValues>-0.019489116966724396 0.8446986079216003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0011317618191242218</internalNodes>
          <leafValues>0.09740311652421951 -0.1748916208744049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.16070204973220825</internalNodes>
          <leafValues>-0.8305438160896301 0.01647058129310608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.0014812462031841278</internalNodes>
          <leafValues>0.055721331387758255 -0.2571372985839844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.1570286750793457</internalNodes>
          <leafValues>-0.02431749552488327 0.7484723925590515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.005115091800689697</internalNodes>
          <leafValues>-0.061466313898563385 0.2585073709487915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 -0.12253054976463318</internalNodes>
          <leafValues>-0.5010719299316406 0.03362172469496727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.022916197776794434</internalNodes>
          <leafValues>-0.10986768454313278 0.1500721573829651</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>91</maxWeakCount>
      <stageThreshold>-0.8995499014854431</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 151 -0.6087156534194946</internalNodes>
          <leafValues>0.40594059228897095 0.007033512461930513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.014006614685058594</internalNodes>
          <leafValues>0.14527906477451324 -0.1487419754266739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.031843140721321106</internalNodes>
          <leafValues>-0.03184455260634422 0.684368908405304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 0.0011521615087985992</internalNodes>
          <leafValues>-0.17044055461883545 0.15472978353500366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.009104050695896149</internalNodes>
          <leafValues>0.5136138796806335 -0.05630121007561684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 -0.006701737642288208</internalNodes>
          <leafValues>0.1509179174900055 -0.1792304515838623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 712 -3.8059428334236145e-05</internalNodes>
          <leafValues>0.12411575764417648 -0.16143596172332764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.003442227840423584</internalNodes>
          <leafValues>0.2487896978855133 -0.044202737510204315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 -4.268530756235123e-05</internalNodes>
          <leafValues>0.07415298372507095 -0.22172339260578156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 -0.04464659094810486</internalNodes>
          <leafValues>-0.25202643871307373 0.09211882203817368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.0004382212646305561</internalNodes>
          <leafValues>-0.2624020278453827 0.04067004844546318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 0.0013210047036409378</internalNodes>
          <leafValues>0.07282403856515884 -0.24991856515407562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 -0.002214789390563965</internalNodes>
          <leafValues>0.14306806027889252 -0.10081958025693893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 0.0005487408488988876</internalNodes>
          <leafValues>-0.1464594304561615 0.13161802291870117</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 654 -0.002720991149544716</internalNodes>
          <leafValues>-0.3083416819572449 0.055160850286483765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 757 -0.018817134201526642</internalNodes>
          <leafValues>0.253702849149704 -0.06600766628980637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 777 0.0036070644855499268</internalNodes>
          <leafValues>-0.0652223601937294 0.24516406655311584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.04084976017475128</internalNodes>
          <leafValues>0.4811328053474426 -0.02945036254823208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.03709302842617035</internalNodes>
          <leafValues>-0.3100890815258026 0.05128825083374977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.16526681184768677</internalNodes>
          <leafValues>0.02212284877896309 -0.8107287883758545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 779 -0.012939054518938065</internalNodes>
          <leafValues>-0.3975805640220642 0.036646194756031036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 -0.014497578144073486</internalNodes>
          <leafValues>0.2856959104537964 -0.054439060389995575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.00846397876739502</internalNodes>
          <leafValues>-0.2758978605270386 0.06327089667320251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.005329512059688568</internalNodes>
          <leafValues>-0.0717715173959732 0.2329641878604889</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 0.02817453444004059</internalNodes>
          <leafValues>0.04374629631638527 -0.36325204372406006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 -0.029544048011302948</internalNodes>
          <leafValues>0.27035558223724365 -0.060550790280103683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.008116617798805237</internalNodes>
          <leafValues>-0.09279289096593857 0.19403840601444244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 791 0.002381628379225731</internalNodes>
          <leafValues>0.06663443893194199 -0.2982916235923767</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 586 -0.0036400295794010162</internalNodes>
          <leafValues>0.19454386830329895 -0.08989711850881577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.011576354503631592</internalNodes>
          <leafValues>0.30998897552490234 -0.05286113917827606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.028308182954788208</internalNodes>
          <leafValues>-0.1083964928984642 0.14141082763671875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.011779271066188812</internalNodes>
          <leafValues>0.3084680736064911 -0.07625854760408401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.05827274173498154</internalNodes>
          <leafValues>0.17536087334156036 -0.1054045557975769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 766 0.011779017746448517</internalNodes>
          <leafValues>-0.051887258887290955 0.3236927390098572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 688 -0.02669467031955719</internalNodes>
          <leafValues>0.17652995884418488 -0.10607410222291946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.002415888011455536</internalNodes>
          <leafValues>-0.20473986864089966 0.08134034276008606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 473 0.0011582113802433014</internalNodes>
          <leafValues>-0.11913660168647766 0.17623087763786316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.00468192994594574</internalNodes>
          <leafValues>0.17066031694412231 -0.09437573701143265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.013094387948513031</internalNodes>
          <leafValues>0.14362914860248566 -0.12093966454267502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 625 -0.0013957368209958076</internalNodes>
          <leafValues>0.33627113699913025 -0.06522668153047562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0007521212100982666</internalNodes>
          <leafValues>-0.1694345772266388 0.10003528743982315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 737 0.05287489295005798</internalNodes>
          <leafValues>-0.08678975701332092 0.2025306522846222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 -0.011935504153370857</internalNodes>
          <leafValues>0.5406006574630737 -0.034377213567495346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -4.7907233238220215e-06</internalNodes>
          <leafValues>0.09115175157785416 -0.2052440345287323</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 807 -0.0032004080712795258</internalNodes>
          <leafValues>-0.27357539534568787 0.060181450098752975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 706 0.00029089488089084625</internalNodes>
          <leafValues>-0.15011589229106903 0.10125654935836792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 602 0.005078814923763275</internalNodes>
          <leafValues>-0.0548047199845314 0.33944109082221985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 -0.03570522367954254</internalNodes>
          <leafValues>-0.2863616645336151 0.06188828870654106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.11771920323371887</internalNodes>
          <leafValues>0.3368785083293915 -0.04347892105579376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 680 -0.0029864925891160965</internalNodes>
          <leafValues>0.21069970726966858 -0.06974289566278458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.003895401954650879</internalNodes>
          <leafValues>-0.3302067518234253 0.046615879982709885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.0001880507916212082</internalNodes>
          <leafValues>-0.12872184813022614 0.12169976532459259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.003041064366698265</internalNodes>
          <leafValues>0.04942769929766655 -0.32736319303512573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.006802879273891449</internalNodes>
          <leafValues>-0.06423192471265793 0.25422489643096924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 0.027713648974895477</internalNodes>
          <leafValues>0.02813333086669445 -0.5533045530319214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 498 0.0036713872104883194</internalNodes>
          <leafValues>0.014137801714241505 -0.845503568649292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 592 0.006043132394552231</internalNodes>
          <leafValues>0.03272007778286934 -0.41349875926971436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.022250384092330933</internalNodes>
          <leafValues>0.13315871357917786 -0.12222103774547577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 661 -0.019038096070289612</internalNodes>
          <leafValues>0.25817450881004333 -0.0616680383682251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.0433381013572216</internalNodes>
          <leafValues>0.4927845895290375 -0.028057249262928963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 -0.019579842686653137</internalNodes>
          <leafValues>0.614204466342926 -0.021260099485516548</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 0.0037654638290405273</internalNodes>
          <leafValues>0.04669085517525673 -0.30446523427963257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 -0.0013463161885738373</internalNodes>
          <leafValues>0.19492536783218384 -0.08147813379764557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.04055668041110039</internalNodes>
          <leafValues>-0.7223516702651978 0.01881960965692997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 -0.0013496316969394684</internalNodes>
          <leafValues>0.1900683045387268 -0.07379547506570816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 809 0.0006469180807471275</internalNodes>
          <leafValues>0.07832706719636917 -0.19182473421096802</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.31603601574897766</internalNodes>
          <leafValues>-0.5888944864273071 0.026423634961247444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 0.03970018029212952</internalNodes>
          <leafValues>0.013177592307329178 -0.9830105900764465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.0006176866590976715</internalNodes>
          <leafValues>-0.15949931740760803 0.0853276252746582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 694 0.07253485918045044</internalNodes>
          <leafValues>0.01901262067258358 -0.7160063982009888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.004168776795268059</internalNodes>
          <leafValues>-0.061652347445487976 0.25810232758522034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 659 -0.0018134098500013351</internalNodes>
          <leafValues>-0.2025734782218933 0.07322294265031815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 619 0.0062758587300777435</internalNodes>
          <leafValues>0.07516375929117203 -0.22646373510360718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 -0.08664359152317047</internalNodes>
          <leafValues>-0.5406911373138428 0.024541186168789864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 787 -0.06026037037372589</internalNodes>
          <leafValues>0.78270423412323 -0.0242571122944355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 811 -0.0007360945455729961</internalNodes>
          <leafValues>-0.26220762729644775 0.06194762885570526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 740 -0.0022834278643131256</internalNodes>
          <leafValues>0.18313677608966827 -0.07677129656076431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 684 -0.0005481019616127014</internalNodes>
          <leafValues>-0.20992065966129303 0.0624869242310524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 737 -0.03927642107009888</internalNodes>
          <leafValues>0.25582149624824524 -0.07352560013532639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 0.04568953067064285</internalNodes>
          <leafValues>-0.026440581306815147 0.558121919631958</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 594 -0.007974025793373585</internalNodes>
          <leafValues>-0.6795870661735535 0.024254776537418365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.0012885015457868576</internalNodes>
          <leafValues>0.18516279757022858 -0.07998286187648773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.09132527559995651</internalNodes>
          <leafValues>-0.482842355966568 0.03191189840435982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.01686156541109085</internalNodes>
          <leafValues>0.45297056436538696 -0.04121169075369835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -9.842589497566223e-05</internalNodes>
          <leafValues>0.09602455049753189 -0.16866716742515564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.18181854486465454</internalNodes>
          <leafValues>0.1800517588853836 -0.0851442962884903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 553 0.02437344193458557</internalNodes>
          <leafValues>-0.030678091570734978 0.5127345323562622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.03397111967206001</internalNodes>
          <leafValues>-0.6992670893669128 0.023967156186699867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 720 -0.034885063767433167</internalNodes>
          <leafValues>-0.3392282724380493 0.05324253439903259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.0041803959757089615</internalNodes>
          <leafValues>-0.06862286478281021 0.24129129946231842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 789 0.004220355302095413</internalNodes>
          <leafValues>-0.07164721935987473 0.19169938564300537</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>95</maxWeakCount>
      <stageThreshold>-0.8005816340446472</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 277 -0.05664220452308655</internalNodes>
          <leafValues>0.25471243262290955 -0.0736377015709877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.02962028980255127</internalNodes>
          <leafValues>-0.13634280860424042 0.1634923219680786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 506 -0.005155686289072037</internalNodes>
          <leafValues>-0.2580592632293701 0.08115573972463608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 0.0011182203888893127</internalNodes>
          <leafValues>-0.15482933819293976 0.11555542796850204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 554 0.03509165346622467</internalNodes>
          <leafValues>-0.02341192215681076 0.5651108622550964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.014315105974674225</internalNodes>
          <leafValues>0.0380575992166996 -0.40907663106918335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 -0.00021376833319664001</internalNodes>
          <leafValues>0.14272268116474152 -0.13561761379241943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 610 0.017857320606708527</internalNodes>
          <leafValues>-0.07162611186504364 0.43164318799972534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 0.0005387552082538605</internalNodes>
          <leafValues>0.07045925408601761 -0.24137544631958008</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.008565828204154968</internalNodes>
          <leafValues>0.16547682881355286 -0.1178412139415741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.014507919549942017</internalNodes>
          <leafValues>0.13723081350326538 -0.13833405077457428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.006127268075942993</internalNodes>
          <leafValues>-0.1091289073228836 0.24192146956920624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.6879110336303711</internalNodes>
          <leafValues>0.303308367729187 -0.043422944843769073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.07726463675498962</internalNodes>
          <leafValues>-0.2814219892024994 0.061312198638916016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.24853092432022095</internalNodes>
          <leafValues>-0.4326440393924713 0.04443400353193283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 676 -0.3049822449684143</internalNodes>
          <leafValues>-0.6554287672042847 0.014662143774330616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 -0.0011031143367290497</internalNodes>
          <leafValues>-0.1880563348531723 0.09352749586105347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 0.037760406732559204</internalNodes>
          <leafValues>-0.027364356443285942 0.670439600944519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 638 -0.002913162112236023</internalNodes>
          <leafValues>0.08899592608213425 -0.24981075525283813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 721 -0.014640763401985168</internalNodes>
          <leafValues>0.1555963009595871 -0.11906470358371735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 -0.0002998984418809414</internalNodes>
          <leafValues>0.179287388920784 -0.0909712016582489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 613 0.04151619225740433</internalNodes>
          <leafValues>-0.0314878448843956 0.6230044960975647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 760 -0.015286467969417572</internalNodes>
          <leafValues>-0.40193474292755127 0.0428604930639267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 728 -0.0152810737490654</internalNodes>
          <leafValues>-0.30761605501174927 0.05049571767449379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.0016858624294400215</internalNodes>
          <leafValues>0.21487551927566528 -0.0633033961057663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.0012389235198497772</internalNodes>
          <leafValues>-0.09422367811203003 0.1739879995584488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.07335656881332397</internalNodes>
          <leafValues>0.07101988047361374 -0.20176421105861664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 0.022661179304122925</internalNodes>
          <leafValues>-0.057127293199300766 0.2959526479244232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.05937131494283676</internalNodes>
          <leafValues>-0.4159851372241974 0.03798791393637657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.050470128655433655</internalNodes>
          <leafValues>-0.32255983352661133 0.045598629862070084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 583 0.002973634749650955</internalNodes>
          <leafValues>-0.11053621768951416 0.13596698641777039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.0005415864288806915</internalNodes>
          <leafValues>-0.25812315940856934 0.05256173014640808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 0.005704279989004135</internalNodes>
          <leafValues>0.0580524206161499 -0.2778536081314087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 678 0.01669614017009735</internalNodes>
          <leafValues>0.041664402931928635 -0.32820484042167664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 650 -0.026693377643823624</internalNodes>
          <leafValues>0.5478955507278442 -0.03046325594186783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 708 0.02256341278553009</internalNodes>
          <leafValues>0.02034584991633892 -0.8088157773017883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.06488977372646332</internalNodes>
          <leafValues>-0.02625938132405281 0.6254910826683044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 761 0.016577042639255524</internalNodes>
          <leafValues>-0.07638904452323914 0.17997461557388306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 733 0.005309079773724079</internalNodes>
          <leafValues>0.04078039526939392 -0.43889978528022766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 0.00039807986468076706</internalNodes>
          <leafValues>-0.08453012257814407 0.17674419283866882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 -0.031846627593040466</internalNodes>
          <leafValues>-0.23849555850028992 0.06634362041950226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.0008097775280475616</internalNodes>
          <leafValues>-0.09485331177711487 0.1599244624376297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 0.006165914237499237</internalNodes>
          <leafValues>-0.07240105420351028 0.19514189660549164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.01662030816078186</internalNodes>
          <leafValues>-0.446572482585907 0.03734728693962097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 667 -0.020323969423770905</internalNodes>
          <leafValues>0.09376996755599976 -0.15425299108028412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.02495240420103073</internalNodes>
          <leafValues>-0.08208665251731873 0.2517752945423126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.26516979932785034</internalNodes>
          <leafValues>-0.7225356101989746 0.018218547105789185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 0.0011731106787919998</internalNodes>
          <leafValues>0.059091441333293915 -0.22376202046871185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.058676715940237045</internalNodes>
          <leafValues>-0.7402276396751404 0.021080676466226578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 664 -0.0016048429533839226</internalNodes>
          <leafValues>0.3123778700828552 -0.04823334515094757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 0.0006192997097969055</internalNodes>
          <leafValues>-0.11617909371852875 0.11958064138889313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 0.007556784898042679</internalNodes>
          <leafValues>0.04312673211097717 -0.33780744671821594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 687 0.00016139261424541473</internalNodes>
          <leafValues>-0.1416056901216507 0.09447610378265381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 483 0.03166704624891281</internalNodes>
          <leafValues>-0.02542947791516781 0.6750932931900024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 -0.008344214409589767</internalNodes>
          <leafValues>0.3359006941318512 -0.03604108840227127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 0.013284169137477875</internalNodes>
          <leafValues>0.06727588921785355 -0.21949681639671326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.010599799454212189</internalNodes>
          <leafValues>-0.5879601836204529 0.02459959127008915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 759 -0.008591433055698872</internalNodes>
          <leafValues>-0.7582286596298218 0.013371940702199936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 752 0.0009237043559551239</internalNodes>
          <leafValues>-0.08489865809679031 0.17098510265350342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 0.05324061959981918</internalNodes>
          <leafValues>0.022510046139359474 -0.6554074287414551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 -0.018202513456344604</internalNodes>
          <leafValues>0.17496392130851746 -0.08805917948484421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.011061608791351318</internalNodes>
          <leafValues>-0.08513627201318741 0.18116122484207153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 796 -0.0009475396946072578</internalNodes>
          <leafValues>-0.23703166842460632 0.05622020363807678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.024222850799560547</internalNodes>
          <leafValues>0.3159485161304474 -0.04597605764865875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 0.002819739282131195</internalNodes>
          <leafValues>-0.05403846502304077 0.2666919529438019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.053089648485183716</internalNodes>
          <leafValues>0.03139317408204079 -0.5633212327957153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.025844745337963104</internalNodes>
          <leafValues>0.15747034549713135 -0.09572896361351013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 -0.036799389868974686</internalNodes>
          <leafValues>-0.3253251612186432 0.052206411957740784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 455 -0.03467287868261337</internalNodes>
          <leafValues>0.7200369834899902 -0.02490556426346302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 713 -0.04972699284553528</internalNodes>
          <leafValues>-0.6975817084312439 0.02759704738855362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 601 0.012728502973914146</internalNodes>
          <leafValues>0.013229078613221645 -0.8016904592514038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 -0.007431972771883011</internalNodes>
          <leafValues>0.2829529345035553 -0.05325913056731224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 759 0.005403999239206314</internalNodes>
          <leafValues>0.0306911151856184 -0.533166229724884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 591 -0.0002747736871242523</internalNodes>
          <leafValues>0.17769581079483032 -0.08557844161987305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.04282856732606888</internalNodes>
          <leafValues>-0.4098936915397644 0.03555867820978165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.00010400079190731049</internalNodes>
          <leafValues>0.07956495136022568 -0.1939084529876709</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.06042902171611786</internalNodes>
          <leafValues>0.028615683317184448 -0.5082021951675415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 0.002650052309036255</internalNodes>
          <leafValues>-0.0650792196393013 0.26387715339660645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 689 5.2723102271556854e-05</internalNodes>
          <leafValues>-0.13698674738407135 0.09785709530115128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.010709017515182495</internalNodes>
          <leafValues>0.15191709995269775 -0.08880447596311569</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 526 -0.03461739420890808</internalNodes>
          <leafValues>-0.2765158712863922 0.06012348458170891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.12194302678108215</internalNodes>
          <leafValues>0.01986023224890232 -0.7307879328727722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 780 -0.0018726717680692673</internalNodes>
          <leafValues>-0.44684821367263794 0.028843874111771584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 -0.0018611308187246323</internalNodes>
          <leafValues>0.19628335535526276 -0.06804834306240082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.1534140706062317</internalNodes>
          <leafValues>0.016607584431767464 -0.806891679763794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 800 0.0028900355100631714</internalNodes>
          <leafValues>0.08311039209365845 -0.1545836627483368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 786 -0.007106304168701172</internalNodes>
          <leafValues>0.22213362157344818 -0.06645578145980835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 790 0.01174711063504219</internalNodes>
          <leafValues>-0.048331841826438904 0.293131023645401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.010071313008666039</internalNodes>
          <leafValues>-0.6780513525009155 0.01978169195353985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 763 -0.0001041218638420105</internalNodes>
          <leafValues>-0.12931625545024872 0.09999380260705948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 665 -0.09744875878095627</internalNodes>
          <leafValues>-0.4949491024017334 0.028098905459046364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 1.2939795851707458e-05</internalNodes>
          <leafValues>-0.11215301603078842 0.11246377229690552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.009100452065467834</internalNodes>
          <leafValues>-0.14837253093719482 0.08598240464925766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 0.12283888459205627</internalNodes>
          <leafValues>-0.04509652405977249 0.3377295434474945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 704 0.0160074383020401</internalNodes>
          <leafValues>0.07356717437505722 -0.22469644248485565</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 1 -1.</_>
        <_>1 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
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
        <_>0 0 1 6 -1.</_>
        <_>0 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 4 -1.</_>
        <_>1 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 1 8 -1.</_>
        <_>0 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 5 -1.</_>
        <_>1 0 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 4 1 -1.</_>
        <_>2 0 2 1 2.</_>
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
        <_>0 0 2 15 -1.</_>
        <_>0 5 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 11 -1.</_>
        <_>2 0 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 1 -1.</_>
        <_>3 0 3 1 2.</_>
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
        <_>0 0 8 1 -1.</_>
        <_>4 0 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 8 20 -1.</_>
        <_>0 0 4 10 2.</_>
        <_>4 10 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 14 -1.</_>
        <_>4 0 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 1 -1.</_>
        <_>5 0 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 15 16 -1.</_>
        <_>5 0 5 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 12 -1.</_>
        <_>6 0 6 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 18 8 -1.</_>
        <_>0 0 9 4 2.</_>
        <_>9 4 9 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 14 -1.</_>
        <_>0 0 10 7 2.</_>
        <_>10 7 10 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 20 -1.</_>
        <_>0 0 10 10 2.</_>
        <_>10 10 10 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 6 -1.</_>
        <_>0 3 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 18 18 -1.</_>
        <_>0 6 18 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 1 -1.</_>
        <_>1 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 5 -1.</_>
        <_>1 1 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 6 -1.</_>
        <_>1 1 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 14 -1.</_>
        <_>5 1 5 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 17 -1.</_>
        <_>5 1 5 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 18 -1.</_>
        <_>5 1 5 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 7 4 -1.</_>
        <_>0 3 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 20 18 -1.</_>
        <_>0 1 10 9 2.</_>
        <_>10 10 10 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 17 2 -1.</_>
        <_>0 2 17 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 5 -1.</_>
        <_>1 2 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 6 -1.</_>
        <_>1 2 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 2 -1.</_>
        <_>0 3 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 7 -1.</_>
        <_>2 2 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 17 -1.</_>
        <_>2 2 2 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 6 10 -1.</_>
        <_>3 2 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 8 14 -1.</_>
        <_>4 2 4 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 8 15 -1.</_>
        <_>4 2 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 18 2 -1.</_>
        <_>6 2 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 13 4 -1.</_>
        <_>0 4 13 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 20 18 -1.</_>
        <_>0 8 20 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 2 3 -1.</_>
        <_>1 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 16 -1.</_>
        <_>2 3 2 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 13 -1.</_>
        <_>3 3 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 12 7 -1.</_>
        <_>4 3 4 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 15 5 -1.</_>
        <_>5 3 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 10 6 -1.</_>
        <_>5 3 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 16 10 -1.</_>
        <_>0 8 16 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 2 1 -1.</_>
        <_>1 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 2 6 -1.</_>
        <_>1 4 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 8 16 -1.</_>
        <_>0 4 4 8 2.</_>
        <_>4 12 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 20 14 -1.</_>
        <_>0 4 10 7 2.</_>
        <_>10 11 10 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 15 2 -1.</_>
        <_>0 6 15 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 10 -1.</_>
        <_>0 7 3 5 2.</_>
        <_>3 12 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 6 -1.</_>
        <_>3 7 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 13 -1.</_>
        <_>6 7 6 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 8 12 -1.</_>
        <_>0 13 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 2 8 -1.</_>
        <_>0 8 1 4 2.</_>
        <_>1 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 2 7 -1.</_>
        <_>1 8 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 13 12 -1.</_>
        <_>0 14 13 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 8 2 -1.</_>
        <_>0 10 4 1 2.</_>
        <_>4 11 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 8 7 -1.</_>
        <_>4 10 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 1 6 -1.</_>
        <_>0 14 1 3 2.</_>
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
        <_>0 11 20 4 -1.</_>
        <_>10 11 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 1 4 -1.</_>
        <_>0 14 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 11 8 -1.</_>
        <_>0 16 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 1 6 -1.</_>
        <_>0 16 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 2 2 -1.</_>
        <_>1 14 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 2 5 -1.</_>
        <_>1 14 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 8 2 -1.</_>
        <_>4 14 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 10 3 -1.</_>
        <_>0 15 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 2 4 -1.</_>
        <_>1 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 3 2 -1.</_>
        <_>0 16 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 2 3 -1.</_>
        <_>1 16 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 2 4 -1.</_>
        <_>0 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 10 4 -1.</_>
        <_>0 18 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 12 3 -1.</_>
        <_>0 17 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 2 1 -1.</_>
        <_>1 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 14 2 -1.</_>
        <_>7 18 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 1 -1.</_>
        <_>2 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 4 -1.</_>
        <_>2 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 4 1 -1.</_>
        <_>3 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 8 -1.</_>
        <_>3 0 2 8 3.</_>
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
        <_>1 0 12 13 -1.</_>
        <_>5 0 4 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 8 18 -1.</_>
        <_>5 0 4 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 15 11 -1.</_>
        <_>6 0 5 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 10 -1.</_>
        <_>7 0 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 9 20 -1.</_>
        <_>1 10 9 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 6 -1.</_>
        <_>1 3 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 15 18 -1.</_>
        <_>1 6 15 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 16 4 -1.</_>
        <_>1 2 16 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 17 15 -1.</_>
        <_>1 5 17 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 2 6 -1.</_>
        <_>1 1 1 3 2.</_>
        <_>2 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 6 15 -1.</_>
        <_>3 1 2 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 6 18 -1.</_>
        <_>3 1 2 18 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 9 16 -1.</_>
        <_>4 1 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 18 15 -1.</_>
        <_>7 1 6 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 18 19 -1.</_>
        <_>7 1 6 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 7 8 -1.</_>
        <_>1 5 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 2 1 -1.</_>
        <_>2 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 10 10 -1.</_>
        <_>6 2 5 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 12 2 -1.</_>
        <_>7 2 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 18 17 -1.</_>
        <_>7 2 6 17 3.</_>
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
        <_>1 2 11 18 -1.</_>
        <_>1 11 11 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 19 18 -1.</_>
        <_>1 8 19 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 1 4 -1.</_>
        <_>1 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 3 15 -1.</_>
        <_>2 3 1 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 18 3 -1.</_>
        <_>7 3 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 18 4 -1.</_>
        <_>7 3 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 8 2 -1.</_>
        <_>1 4 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 18 16 -1.</_>
        <_>1 3 9 8 2.</_>
        <_>10 11 9 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 10 6 -1.</_>
        <_>1 6 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 12 15 -1.</_>
        <_>1 8 12 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 4 8 -1.</_>
        <_>3 4 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 6 15 -1.</_>
        <_>3 4 2 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 4 6 -1.</_>
        <_>3 5 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 9 6 -1.</_>
        <_>4 5 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 6 11 -1.</_>
        <_>4 5 3 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 4 4 -1.</_>
        <_>1 6 2 2 2.</_>
        <_>3 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 15 12 -1.</_>
        <_>1 10 15 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 6 5 -1.</_>
        <_>3 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 12 6 -1.</_>
        <_>5 7 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 18 3 -1.</_>
        <_>7 9 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 7 3 -1.</_>
        <_>1 10 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 15 6 -1.</_>
        <_>1 12 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 6 2 -1.</_>
        <_>4 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 6 2 -1.</_>
        <_>4 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 6 3 -1.</_>
        <_>4 12 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 16 6 -1.</_>
        <_>9 13 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 14 6 -1.</_>
        <_>1 16 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 1 2 -1.</_>
        <_>1 15 1 1 2.</_>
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
        <_>1 14 6 5 -1.</_>
        <_>3 14 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 8 2 -1.</_>
        <_>5 14 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 19 15 1 -1.</_>
        <_>6 19 5 1 3.</_>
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
        <_>2 0 9 14 -1.</_>
        <_>5 0 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 14 2 -1.</_>
        <_>2 0 7 1 2.</_>
        <_>9 1 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 14 10 -1.</_>
        <_>9 0 7 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 14 4 -1.</_>
        <_>2 2 14 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 16 4 -1.</_>
        <_>2 2 16 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 4 14 -1.</_>
        <_>4 1 2 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 12 -1.</_>
        <_>5 1 3 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 18 16 -1.</_>
        <_>8 1 6 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 18 19 -1.</_>
        <_>8 1 6 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 17 18 -1.</_>
        <_>2 7 17 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 2 12 -1.</_>
        <_>2 3 1 6 2.</_>
        <_>3 9 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 4 10 -1.</_>
        <_>4 3 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 15 2 -1.</_>
        <_>7 3 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 12 2 -1.</_>
        <_>2 4 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 12 15 -1.</_>
        <_>2 8 12 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 3 11 -1.</_>
        <_>3 4 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 6 10 -1.</_>
        <_>4 4 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 16 14 -1.</_>
        <_>2 4 8 7 2.</_>
        <_>10 11 8 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 3 9 -1.</_>
        <_>3 5 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 3 13 -1.</_>
        <_>3 5 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 18 2 -1.</_>
        <_>11 5 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 10 4 -1.</_>
        <_>2 7 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 16 15 -1.</_>
        <_>2 10 16 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 17 8 -1.</_>
        <_>2 9 17 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 10 -1.</_>
        <_>3 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 9 12 -1.</_>
        <_>2 14 9 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 3 4 -1.</_>
        <_>3 9 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 9 4 -1.</_>
        <_>5 9 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 7 10 -1.</_>
        <_>2 14 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 3 4 -1.</_>
        <_>3 11 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 4 6 -1.</_>
        <_>2 12 2 3 2.</_>
        <_>4 15 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 14 14 6 -1.</_>
        <_>2 17 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 9 2 -1.</_>
        <_>2 18 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 19 15 1 -1.</_>
        <_>7 19 5 1 3.</_>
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
        <_>3 0 8 9 -1.</_>
        <_>7 0 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 8 10 -1.</_>
        <_>7 0 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 6 -1.</_>
        <_>3 0 5 3 2.</_>
        <_>8 3 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 14 4 -1.</_>
        <_>10 0 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 7 18 -1.</_>
        <_>3 6 7 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 16 16 -1.</_>
        <_>3 0 8 8 2.</_>
        <_>11 8 8 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 6 -1.</_>
        <_>3 2 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 12 6 -1.</_>
        <_>3 3 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 13 18 -1.</_>
        <_>3 6 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 4 8 -1.</_>
        <_>3 1 2 4 2.</_>
        <_>5 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 9 12 -1.</_>
        <_>6 1 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 9 14 -1.</_>
        <_>6 1 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 6 18 -1.</_>
        <_>3 7 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 11 12 -1.</_>
        <_>3 5 11 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 13 18 -1.</_>
        <_>3 7 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 14 18 -1.</_>
        <_>3 7 14 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 8 15 -1.</_>
        <_>3 7 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 13 18 -1.</_>
        <_>3 8 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 15 18 -1.</_>
        <_>3 8 15 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 2 6 -1.</_>
        <_>3 3 1 3 2.</_>
        <_>4 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 5 12 -1.</_>
        <_>3 7 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 16 6 -1.</_>
        <_>3 7 16 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 3 1 -1.</_>
        <_>4 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 3 7 -1.</_>
        <_>4 5 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 11 12 -1.</_>
        <_>3 9 11 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 3 2 -1.</_>
        <_>4 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 7 6 -1.</_>
        <_>3 10 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 2 2 -1.</_>
        <_>3 9 1 1 2.</_>
        <_>4 10 1 1 2.</_>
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
        <_>3 12 3 3 -1.</_>
        <_>4 12 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 12 4 2 -1.</_>
        <_>3 12 2 1 2.</_>
        <_>5 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 13 3 2 -1.</_>
        <_>4 13 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 5 3 -1.</_>
        <_>3 15 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 9 3 -1.</_>
        <_>3 16 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 16 8 4 -1.</_>
        <_>3 16 4 2 2.</_>
        <_>7 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 2 1 -1.</_>
        <_>4 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 16 3 -1.</_>
        <_>11 17 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 18 8 2 -1.</_>
        <_>7 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 3 8 -1.</_>
        <_>4 4 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 14 -1.</_>
        <_>7 0 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 5 8 -1.</_>
        <_>4 4 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 7 2 -1.</_>
        <_>4 1 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 10 4 -1.</_>
        <_>4 2 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 11 4 -1.</_>
        <_>4 2 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 13 6 -1.</_>
        <_>4 3 13 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 6 4 -1.</_>
        <_>4 1 3 2 2.</_>
        <_>7 3 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 9 8 -1.</_>
        <_>7 1 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 5 2 -1.</_>
        <_>4 2 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 10 2 -1.</_>
        <_>4 1 5 1 2.</_>
        <_>9 2 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 14 12 -1.</_>
        <_>4 5 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 15 3 -1.</_>
        <_>4 2 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 1 8 -1.</_>
        <_>4 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 9 7 -1.</_>
        <_>7 2 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 12 16 -1.</_>
        <_>4 2 6 8 2.</_>
        <_>10 10 6 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 2 4 -1.</_>
        <_>4 3 1 2 2.</_>
        <_>5 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 2 6 -1.</_>
        <_>4 3 1 3 2.</_>
        <_>5 6 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 8 16 -1.</_>
        <_>4 3 4 8 2.</_>
        <_>8 11 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 6 12 -1.</_>
        <_>4 7 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 12 14 -1.</_>
        <_>4 3 6 7 2.</_>
        <_>10 10 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 15 6 -1.</_>
        <_>4 6 15 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 6 10 -1.</_>
        <_>4 4 3 5 2.</_>
        <_>7 9 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 6 16 -1.</_>
        <_>4 12 6 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 15 4 -1.</_>
        <_>4 6 15 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 9 12 -1.</_>
        <_>4 10 9 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 9 7 -1.</_>
        <_>7 7 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 5 3 -1.</_>
        <_>4 8 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 12 7 -1.</_>
        <_>10 7 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 2 2 -1.</_>
        <_>4 8 1 1 2.</_>
        <_>5 9 1 1 2.</_>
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
        <_>4 9 4 2 -1.</_>
        <_>6 9 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 4 3 -1.</_>
        <_>4 10 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 6 4 -1.</_>
        <_>7 10 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 10 4 -1.</_>
        <_>4 10 5 2 2.</_>
        <_>9 12 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 4 4 -1.</_>
        <_>4 11 2 2 2.</_>
        <_>6 13 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 5 6 -1.</_>
        <_>4 13 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 10 8 -1.</_>
        <_>4 11 5 4 2.</_>
        <_>9 15 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 4 3 -1.</_>
        <_>4 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 8 6 -1.</_>
        <_>4 12 4 3 2.</_>
        <_>8 15 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 5 3 -1.</_>
        <_>4 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 11 6 -1.</_>
        <_>4 15 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 15 6 -1.</_>
        <_>4 16 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 15 4 5 -1.</_>
        <_>6 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 4 2 -1.</_>
        <_>6 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 18 6 2 -1.</_>
        <_>6 18 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 18 6 2 -1.</_>
        <_>7 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 10 1 -1.</_>
        <_>9 19 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 4 1 -1.</_>
        <_>7 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 2 10 -1.</_>
        <_>5 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 7 -1.</_>
        <_>8 0 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 6 10 -1.</_>
        <_>8 0 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 13 -1.</_>
        <_>8 0 3 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 14 -1.</_>
        <_>8 0 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 15 -1.</_>
        <_>8 0 3 15 3.</_>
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
        <_>5 0 8 8 -1.</_>
        <_>5 4 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 10 2 -1.</_>
        <_>5 1 10 1 2.</_>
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
        <_>5 0 13 4 -1.</_>
        <_>5 2 13 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 14 6 -1.</_>
        <_>5 3 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 15 6 -1.</_>
        <_>5 3 15 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 3 6 -1.</_>
        <_>6 1 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 9 6 -1.</_>
        <_>8 1 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 9 7 -1.</_>
        <_>8 1 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 9 9 -1.</_>
        <_>8 1 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 15 3 -1.</_>
        <_>10 1 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 2 4 -1.</_>
        <_>5 2 1 2 2.</_>
        <_>6 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 10 1 -1.</_>
        <_>10 2 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 10 12 -1.</_>
        <_>5 6 10 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 13 8 -1.</_>
        <_>5 6 13 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 3 4 -1.</_>
        <_>6 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 9 7 -1.</_>
        <_>8 3 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 14 17 -1.</_>
        <_>12 3 7 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 4 -1.</_>
        <_>5 6 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 9 2 -1.</_>
        <_>5 5 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 3 1 -1.</_>
        <_>6 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 3 4 -1.</_>
        <_>6 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 9 10 -1.</_>
        <_>8 5 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 14 2 -1.</_>
        <_>5 5 7 1 2.</_>
        <_>12 6 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 12 4 -1.</_>
        <_>5 7 12 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 1 3 -1.</_>
        <_>5 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 4 -1.</_>
        <_>7 7 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 8 2 -1.</_>
        <_>5 8 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 1 6 -1.</_>
        <_>5 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 3 12 -1.</_>
        <_>6 8 1 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 2 6 -1.</_>
        <_>5 10 2 2 3.</_>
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
        <_>5 8 8 4 -1.</_>
        <_>5 8 4 2 2.</_>
        <_>9 10 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 10 4 -1.</_>
        <_>5 8 5 2 2.</_>
        <_>10 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 10 6 -1.</_>
        <_>5 8 5 3 2.</_>
        <_>10 11 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 1 3 -1.</_>
        <_>5 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 2 3 -1.</_>
        <_>5 10 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 4 6 -1.</_>
        <_>5 11 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 6 4 -1.</_>
        <_>5 11 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 2 5 -1.</_>
        <_>6 10 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 4 4 -1.</_>
        <_>5 10 2 2 2.</_>
        <_>7 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 4 5 -1.</_>
        <_>7 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 6 6 -1.</_>
        <_>7 10 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 6 6 -1.</_>
        <_>8 10 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 3 9 -1.</_>
        <_>6 11 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 4 2 -1.</_>
        <_>7 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 6 6 -1.</_>
        <_>8 11 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 12 6 -1.</_>
        <_>5 11 6 3 2.</_>
        <_>11 14 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 8 6 -1.</_>
        <_>5 12 4 3 2.</_>
        <_>9 15 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 6 6 -1.</_>
        <_>5 14 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 13 4 4 -1.</_>
        <_>5 13 2 2 2.</_>
        <_>7 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 13 10 3 -1.</_>
        <_>10 13 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 13 6 6 -1.</_>
        <_>5 15 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 13 11 6 -1.</_>
        <_>5 15 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 4 4 -1.</_>
        <_>5 14 2 2 2.</_>
        <_>7 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 4 6 -1.</_>
        <_>5 16 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 5 6 -1.</_>
        <_>5 16 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 12 6 -1.</_>
        <_>5 17 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 7 3 -1.</_>
        <_>5 16 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 7 3 -1.</_>
        <_>5 17 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 2 8 -1.</_>
        <_>6 4 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 14 -1.</_>
        <_>8 0 2 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 4 16 -1.</_>
        <_>8 0 2 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 3 -1.</_>
        <_>9 0 3 3 2.</_>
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
        <_>6 0 6 14 -1.</_>
        <_>9 0 3 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 16 -1.</_>
        <_>9 0 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 4 4 -1.</_>
        <_>6 2 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 4 -1.</_>
        <_>6 2 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 7 15 -1.</_>
        <_>6 5 7 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 8 2 -1.</_>
        <_>6 1 8 1 2.</_>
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
        <_>6 0 12 2 -1.</_>
        <_>6 1 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 13 2 -1.</_>
        <_>6 1 13 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 2 -1.</_>
        <_>6 1 14 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 6 2 -1.</_>
        <_>6 1 3 1 2.</_>
        <_>9 2 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 9 6 -1.</_>
        <_>9 1 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 9 8 -1.</_>
        <_>9 1 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 3 5 -1.</_>
        <_>7 2 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 2 9 -1.</_>
        <_>6 5 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 8 -1.</_>
        <_>9 2 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 9 -1.</_>
        <_>9 2 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 6 10 -1.</_>
        <_>6 7 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 12 10 -1.</_>
        <_>6 7 12 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 3 -1.</_>
        <_>7 3 1 3 3.</_>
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
        <_>6 3 9 9 -1.</_>
        <_>9 3 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 10 12 -1.</_>
        <_>6 3 5 6 2.</_>
        <_>11 9 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 9 6 -1.</_>
        <_>6 5 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 14 6 -1.</_>
        <_>6 6 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 2 4 -1.</_>
        <_>7 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 3 4 -1.</_>
        <_>7 4 1 4 3.</_>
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
        <_>6 4 9 12 -1.</_>
        <_>9 4 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 5 4 -1.</_>
        <_>6 6 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 9 6 -1.</_>
        <_>6 7 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 2 10 -1.</_>
        <_>6 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 2 -1.</_>
        <_>6 6 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 9 1 -1.</_>
        <_>9 5 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 9 2 -1.</_>
        <_>9 5 3 2 3.</_>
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
        <_>6 6 6 13 -1.</_>
        <_>8 6 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 13 4 -1.</_>
        <_>6 8 13 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 2 -1.</_>
        <_>7 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 4 7 -1.</_>
        <_>8 7 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 8 9 -1.</_>
        <_>10 7 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 10 8 -1.</_>
        <_>11 7 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 8 2 -1.</_>
        <_>6 8 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 11 4 -1.</_>
        <_>6 9 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 2 8 -1.</_>
        <_>7 8 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 6 -1.</_>
        <_>6 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 10 2 -1.</_>
        <_>6 8 5 1 2.</_>
        <_>11 9 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 7 2 -1.</_>
        <_>6 9 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 10 12 -1.</_>
        <_>6 12 10 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 3 6 -1.</_>
        <_>6 11 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 4 2 -1.</_>
        <_>6 10 4 1 2.</_>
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
        <_>6 10 2 4 -1.</_>
        <_>7 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 10 -1.</_>
        <_>7 10 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 2 6 -1.</_>
        <_>6 12 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 4 5 -1.</_>
        <_>8 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 6 -1.</_>
        <_>6 12 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 4 6 -1.</_>
        <_>6 12 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 3 3 -1.</_>
        <_>7 11 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 2 6 -1.</_>
        <_>7 11 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 2 7 -1.</_>
        <_>7 11 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 2 6 -1.</_>
        <_>6 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 6 2 -1.</_>
        <_>6 11 3 1 2.</_>
        <_>9 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 4 6 -1.</_>
        <_>6 13 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 8 5 -1.</_>
        <_>10 12 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 6 6 -1.</_>
        <_>6 14 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 12 6 -1.</_>
        <_>6 12 6 3 2.</_>
        <_>12 15 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 3 2 -1.</_>
        <_>7 14 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 3 5 -1.</_>
        <_>7 14 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 3 3 -1.</_>
        <_>6 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 3 1 -1.</_>
        <_>7 16 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 3 3 -1.</_>
        <_>6 17 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 17 3 3 -1.</_>
        <_>6 18 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 17 9 3 -1.</_>
        <_>6 18 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 3 11 -1.</_>
        <_>8 0 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 2 3 -1.</_>
        <_>7 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 4 17 -1.</_>
        <_>9 0 2 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 9 1 -1.</_>
        <_>10 0 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 9 7 -1.</_>
        <_>10 0 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 16 -1.</_>
        <_>10 0 3 16 2.</_>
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
        <_>7 0 8 2 -1.</_>
        <_>7 0 4 1 2.</_>
        <_>11 1 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 5 2 -1.</_>
        <_>7 1 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 12 1 -1.</_>
        <_>13 0 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 2 -1.</_>
        <_>7 1 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 7 2 -1.</_>
        <_>7 1 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 7 4 -1.</_>
        <_>7 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 8 3 -1.</_>
        <_>7 1 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 13 2 -1.</_>
        <_>7 1 13 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 2 6 -1.</_>
        <_>7 4 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 9 15 -1.</_>
        <_>10 1 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 4 15 -1.</_>
        <_>7 6 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 11 6 -1.</_>
        <_>7 3 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 8 18 -1.</_>
        <_>7 2 4 9 2.</_>
        <_>11 11 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 12 16 -1.</_>
        <_>11 2 4 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 10 -1.</_>
        <_>7 7 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 18 -1.</_>
        <_>7 8 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 7 18 -1.</_>
        <_>7 8 7 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 8 9 -1.</_>
        <_>7 5 8 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 5 -1.</_>
        <_>8 3 1 5 3.</_>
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
        <_>7 3 4 15 -1.</_>
        <_>7 8 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 13 4 -1.</_>
        <_>7 5 13 2 2.</_>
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
        <_>7 4 6 2 -1.</_>
        <_>10 4 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 6 4 -1.</_>
        <_>7 6 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 8 10 -1.</_>
        <_>7 9 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 2 2 -1.</_>
        <_>7 5 1 1 2.</_>
        <_>8 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 9 1 -1.</_>
        <_>10 5 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 9 5 -1.</_>
        <_>10 5 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 8 1 -1.</_>
        <_>11 5 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 7 14 -1.</_>
        <_>7 12 7 7 2.</_>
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
        <_>7 6 2 6 -1.</_>
        <_>7 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 2 -1.</_>
        <_>7 7 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 6 -1.</_>
        <_>7 8 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 1 6 -1.</_>
        <_>7 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 6 -1.</_>
        <_>7 9 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 4 -1.</_>
        <_>7 9 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 6 12 -1.</_>
        <_>10 7 3 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 4 4 -1.</_>
        <_>7 9 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 5 4 -1.</_>
        <_>7 9 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 6 2 -1.</_>
        <_>7 8 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 11 10 -1.</_>
        <_>7 12 11 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 8 -1.</_>
        <_>9 8 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 9 -1.</_>
        <_>9 8 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 4 -1.</_>
        <_>7 8 3 2 2.</_>
        <_>10 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 9 -1.</_>
        <_>7 11 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 8 6 -1.</_>
        <_>7 8 4 3 2.</_>
        <_>11 11 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 1 6 -1.</_>
        <_>7 11 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 2 6 -1.</_>
        <_>7 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 4 -1.</_>
        <_>7 9 2 2 2.</_>
        <_>9 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 10 -1.</_>
        <_>7 14 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 5 2 -1.</_>
        <_>7 10 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 1 6 -1.</_>
        <_>7 12 1 2 3.</_>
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
        <_>7 10 4 4 -1.</_>
        <_>7 10 2 2 2.</_>
        <_>9 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 5 -1.</_>
        <_>9 10 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 2 -1.</_>
        <_>7 11 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 4 -1.</_>
        <_>7 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 4 -1.</_>
        <_>7 10 3 2 2.</_>
        <_>10 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 8 -1.</_>
        <_>10 10 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 5 8 -1.</_>
        <_>7 14 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 2 6 -1.</_>
        <_>8 11 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 6 2 -1.</_>
        <_>7 11 3 1 2.</_>
        <_>10 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 9 2 -1.</_>
        <_>10 11 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 6 -1.</_>
        <_>7 13 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 1 3 -1.</_>
        <_>7 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 2 5 -1.</_>
        <_>8 12 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 3 7 -1.</_>
        <_>8 12 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 3 6 -1.</_>
        <_>7 14 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 5 6 -1.</_>
        <_>7 14 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 1 6 -1.</_>
        <_>7 15 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 2 3 -1.</_>
        <_>8 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 3 4 -1.</_>
        <_>8 13 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 3 3 -1.</_>
        <_>7 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 8 5 -1.</_>
        <_>11 13 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 2 2 -1.</_>
        <_>8 14 1 2 2.</_>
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
        <_>7 15 4 2 -1.</_>
        <_>7 15 2 1 2.</_>
        <_>9 16 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 3 1 -1.</_>
        <_>8 16 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 17 4 3 -1.</_>
        <_>7 18 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 18 12 2 -1.</_>
        <_>13 18 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 3 4 -1.</_>
        <_>8 2 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 9 6 -1.</_>
        <_>11 0 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 20 -1.</_>
        <_>8 0 3 10 2.</_>
        <_>11 10 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 9 12 -1.</_>
        <_>11 0 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 4 -1.</_>
        <_>8 2 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 1 -1.</_>
        <_>14 0 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 3 -1.</_>
        <_>8 1 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 4 -1.</_>
        <_>8 2 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 16 -1.</_>
        <_>14 0 6 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 8 2 -1.</_>
        <_>8 1 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 9 2 -1.</_>
        <_>8 1 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 4 -1.</_>
        <_>8 2 12 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 2 -1.</_>
        <_>9 1 1 2 3.</_>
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
        <_>8 1 5 9 -1.</_>
        <_>8 4 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 1 8 -1.</_>
        <_>8 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 8 -1.</_>
        <_>9 2 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 4 4 -1.</_>
        <_>8 2 2 2 2.</_>
        <_>10 4 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 9 5 -1.</_>
        <_>11 2 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 18 -1.</_>
        <_>8 8 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 5 6 -1.</_>
        <_>8 5 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 8 12 -1.</_>
        <_>8 8 8 6 2.</_>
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
        <_>8 3 6 5 -1.</_>
        <_>11 3 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 10 6 -1.</_>
        <_>8 5 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 6 16 -1.</_>
        <_>10 4 2 16 3.</_>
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
        <_>8 4 9 9 -1.</_>
        <_>11 4 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 4 4 -1.</_>
        <_>8 6 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 12 10 -1.</_>
        <_>12 4 4 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 5 6 -1.</_>
        <_>8 7 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 5 15 -1.</_>
        <_>8 9 5 5 3.</_>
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
        <_>8 5 3 5 -1.</_>
        <_>9 5 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 3 6 -1.</_>
        <_>9 5 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 2 -1.</_>
        <_>11 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 9 7 -1.</_>
        <_>11 5 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 6 -1.</_>
        <_>8 8 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 3 -1.</_>
        <_>9 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 2 6 -1.</_>
        <_>8 9 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 6 -1.</_>
        <_>8 9 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 8 8 -1.</_>
        <_>12 7 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 2 -1.</_>
        <_>9 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 10 -1.</_>
        <_>9 8 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 6 6 -1.</_>
        <_>8 8 3 3 2.</_>
        <_>11 11 3 3 2.</_>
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
        <_>8 8 4 6 -1.</_>
        <_>8 11 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 12 8 -1.</_>
        <_>8 12 12 4 2.</_>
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
        <_>8 9 2 9 -1.</_>
        <_>9 9 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 6 -1.</_>
        <_>8 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 6 4 -1.</_>
        <_>8 9 3 2 2.</_>
        <_>11 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 6 3 -1.</_>
        <_>11 9 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 6 6 -1.</_>
        <_>8 9 3 3 2.</_>
        <_>11 12 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 1 6 -1.</_>
        <_>8 12 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 6 -1.</_>
        <_>8 12 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 1 2 -1.</_>
        <_>8 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 6 -1.</_>
        <_>8 14 2 3 2.</_>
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
        <_>8 12 3 2 -1.</_>
        <_>8 13 3 1 2.</_>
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
        <_>8 13 9 4 -1.</_>
        <_>11 13 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 1 3 -1.</_>
        <_>8 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 1 -1.</_>
        <_>12 14 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 4 3 -1.</_>
        <_>8 15 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 4 6 -1.</_>
        <_>8 16 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 5 6 -1.</_>
        <_>8 16 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 2 2 -1.</_>
        <_>9 15 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 3 4 -1.</_>
        <_>9 15 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 3 3 -1.</_>
        <_>8 17 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 3 1 -1.</_>
        <_>9 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 10 3 -1.</_>
        <_>13 17 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 12 2 -1.</_>
        <_>8 19 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 1 3 -1.</_>
        <_>9 1 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 2 3 -1.</_>
        <_>9 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 6 12 -1.</_>
        <_>11 0 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 6 14 -1.</_>
        <_>11 0 2 14 3.</_>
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
        <_>9 0 3 3 -1.</_>
        <_>9 1 3 1 3.</_>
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
        <_>9 0 5 2 -1.</_>
        <_>9 1 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 10 2 -1.</_>
        <_>9 0 5 1 2.</_>
        <_>14 1 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 5 4 -1.</_>
        <_>9 2 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 5 9 -1.</_>
        <_>9 3 5 3 3.</_>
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
        <_>9 1 7 2 -1.</_>
        <_>9 2 7 1 2.</_>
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
        <_>9 2 5 6 -1.</_>
        <_>9 4 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 10 9 -1.</_>
        <_>9 5 10 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 2 -1.</_>
        <_>9 3 1 1 2.</_>
        <_>10 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 4 -1.</_>
        <_>9 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 9 8 -1.</_>
        <_>12 3 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 4 3 -1.</_>
        <_>9 5 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 4 4 -1.</_>
        <_>9 6 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 6 2 -1.</_>
        <_>12 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 4 4 -1.</_>
        <_>9 7 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 8 5 -1.</_>
        <_>13 5 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 4 -1.</_>
        <_>10 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 5 4 -1.</_>
        <_>9 8 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 8 2 -1.</_>
        <_>9 7 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 3 4 -1.</_>
        <_>9 9 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 8 2 -1.</_>
        <_>9 8 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 4 -1.</_>
        <_>9 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 6 -1.</_>
        <_>12 8 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 2 -1.</_>
        <_>9 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 8 2 -1.</_>
        <_>9 10 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 1 4 -1.</_>
        <_>9 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 1 10 -1.</_>
        <_>9 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 6 -1.</_>
        <_>9 12 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 6 2 -1.</_>
        <_>12 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 6 6 -1.</_>
        <_>9 10 3 3 2.</_>
        <_>12 13 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 6 8 -1.</_>
        <_>9 10 3 4 2.</_>
        <_>12 14 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 6 3 -1.</_>
        <_>12 11 3 3 2.</_>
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
        <_>9 12 3 4 -1.</_>
        <_>9 14 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 6 6 -1.</_>
        <_>9 14 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 1 2 -1.</_>
        <_>9 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 4 6 -1.</_>
        <_>11 13 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 3 5 -1.</_>
        <_>10 14 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 3 3 -1.</_>
        <_>9 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 3 5 -1.</_>
        <_>10 15 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 2 3 -1.</_>
        <_>10 16 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 17 3 3 -1.</_>
        <_>10 17 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 2 -1.</_>
        <_>10 0 1 1 2.</_>
        <_>11 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 6 -1.</_>
        <_>10 3 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 6 1 -1.</_>
        <_>13 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 4 15 -1.</_>
        <_>10 5 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 8 15 -1.</_>
        <_>14 0 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 10 15 -1.</_>
        <_>15 0 5 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 3 2 -1.</_>
        <_>11 1 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 3 3 -1.</_>
        <_>11 1 1 3 3.</_>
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
        <_>10 2 3 4 -1.</_>
        <_>11 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 8 6 -1.</_>
        <_>10 4 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 3 3 -1.</_>
        <_>11 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 4 13 -1.</_>
        <_>12 3 2 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 1 15 -1.</_>
        <_>10 9 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 4 6 -1.</_>
        <_>10 7 4 3 2.</_>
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
        <_>10 5 2 4 -1.</_>
        <_>11 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 6 -1.</_>
        <_>11 5 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 6 4 -1.</_>
        <_>13 5 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 9 8 -1.</_>
        <_>13 5 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 1 9 -1.</_>
        <_>10 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 7 4 -1.</_>
        <_>10 8 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 1 4 -1.</_>
        <_>10 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 3 3 -1.</_>
        <_>11 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 6 5 -1.</_>
        <_>13 7 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 10 4 -1.</_>
        <_>10 7 5 2 2.</_>
        <_>15 9 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 4 9 -1.</_>
        <_>10 11 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 5 2 -1.</_>
        <_>10 9 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 3 2 -1.</_>
        <_>10 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 1 10 -1.</_>
        <_>10 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 9 6 -1.</_>
        <_>10 12 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 4 -1.</_>
        <_>10 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 9 4 -1.</_>
        <_>13 11 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 4 4 -1.</_>
        <_>12 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 2 7 -1.</_>
        <_>11 13 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 2 2 -1.</_>
        <_>10 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 8 6 -1.</_>
        <_>14 14 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 10 3 -1.</_>
        <_>15 14 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 6 4 -1.</_>
        <_>10 17 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 2 2 -1.</_>
        <_>11 0 1 1 2.</_>
        <_>12 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 6 12 -1.</_>
        <_>13 0 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 9 1 -1.</_>
        <_>14 0 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 3 10 -1.</_>
        <_>11 5 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 4 3 -1.</_>
        <_>11 1 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 3 3 -1.</_>
        <_>12 1 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 1 18 -1.</_>
        <_>11 7 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 3 12 -1.</_>
        <_>12 1 1 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 4 7 -1.</_>
        <_>13 1 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 9 14 -1.</_>
        <_>14 1 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 5 -1.</_>
        <_>12 2 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 6 -1.</_>
        <_>12 2 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 9 18 -1.</_>
        <_>11 11 9 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 5 -1.</_>
        <_>12 3 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 4 10 -1.</_>
        <_>11 9 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 3 4 -1.</_>
        <_>12 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 4 4 -1.</_>
        <_>11 5 2 2 2.</_>
        <_>13 7 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 3 3 -1.</_>
        <_>12 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 9 9 -1.</_>
        <_>14 6 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 6 6 -1.</_>
        <_>14 7 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 6 5 -1.</_>
        <_>14 8 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 2 -1.</_>
        <_>11 9 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 4 6 -1.</_>
        <_>13 10 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 4 1 -1.</_>
        <_>13 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 9 4 -1.</_>
        <_>14 12 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 4 1 -1.</_>
        <_>13 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 6 5 -1.</_>
        <_>14 13 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 3 3 -1.</_>
        <_>12 15 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 9 2 -1.</_>
        <_>14 16 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 1 3 -1.</_>
        <_>12 1 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 4 20 -1.</_>
        <_>12 0 2 10 2.</_>
        <_>14 10 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 8 10 -1.</_>
        <_>16 0 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 2 2 -1.</_>
        <_>12 1 1 1 2.</_>
        <_>13 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 8 17 -1.</_>
        <_>16 1 4 17 2.</_>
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
        <_>12 4 3 5 -1.</_>
        <_>13 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 2 6 -1.</_>
        <_>12 7 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 4 12 -1.</_>
        <_>12 10 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 6 11 -1.</_>
        <_>14 5 2 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 8 5 -1.</_>
        <_>16 5 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 4 8 -1.</_>
        <_>12 11 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 6 4 -1.</_>
        <_>12 9 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 2 5 -1.</_>
        <_>13 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 2 4 -1.</_>
        <_>12 10 1 2 2.</_>
        <_>13 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 3 7 -1.</_>
        <_>13 10 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 6 8 -1.</_>
        <_>12 10 3 4 2.</_>
        <_>15 14 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 4 6 -1.</_>
        <_>12 12 2 3 2.</_>
        <_>14 15 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 6 6 -1.</_>
        <_>15 13 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 17 2 2 -1.</_>
        <_>12 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 1 18 -1.</_>
        <_>13 6 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 2 8 -1.</_>
        <_>13 4 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 17 -1.</_>
        <_>16 1 3 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 6 10 -1.</_>
        <_>15 2 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 6 14 -1.</_>
        <_>16 2 3 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 3 2 6 -1.</_>
        <_>14 3 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 6 4 -1.</_>
        <_>15 4 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 5 9 -1.</_>
        <_>13 7 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 6 7 -1.</_>
        <_>15 5 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 6 8 -1.</_>
        <_>15 5 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 2 6 -1.</_>
        <_>13 6 1 3 2.</_>
        <_>14 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 3 10 -1.</_>
        <_>13 11 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 4 10 -1.</_>
        <_>13 11 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 2 6 -1.</_>
        <_>13 7 1 3 2.</_>
        <_>14 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 6 8 -1.</_>
        <_>16 9 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 4 6 -1.</_>
        <_>13 11 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 4 10 -1.</_>
        <_>13 10 2 5 2.</_>
        <_>15 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 6 10 -1.</_>
        <_>13 10 3 5 2.</_>
        <_>16 15 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 4 4 -1.</_>
        <_>15 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 4 8 -1.</_>
        <_>13 12 2 4 2.</_>
        <_>15 16 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 14 4 2 -1.</_>
        <_>13 15 4 1 2.</_>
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
        <_>14 0 4 1 -1.</_>
        <_>16 0 2 1 2.</_>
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
        <_>14 0 6 20 -1.</_>
        <_>16 0 2 20 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 10 -1.</_>
        <_>14 0 3 5 2.</_>
        <_>17 5 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 18 -1.</_>
        <_>17 0 3 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 2 6 -1.</_>
        <_>14 4 1 3 2.</_>
        <_>15 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 13 -1.</_>
        <_>17 4 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 2 2 -1.</_>
        <_>15 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 2 4 -1.</_>
        <_>14 5 1 2 2.</_>
        <_>15 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 4 4 -1.</_>
        <_>14 5 2 2 2.</_>
        <_>16 7 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 6 8 -1.</_>
        <_>17 5 3 8 2.</_>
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
        <_>14 6 4 6 -1.</_>
        <_>14 6 2 3 2.</_>
        <_>16 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 5 12 -1.</_>
        <_>14 11 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 2 8 -1.</_>
        <_>14 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 6 8 -1.</_>
        <_>17 8 3 8 2.</_>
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
        <_>14 9 6 1 -1.</_>
        <_>17 9 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 2 6 -1.</_>
        <_>14 10 1 3 2.</_>
        <_>15 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 4 8 -1.</_>
        <_>14 10 2 4 2.</_>
        <_>16 14 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 4 4 -1.</_>
        <_>14 12 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 4 8 -1.</_>
        <_>14 11 2 4 2.</_>
        <_>16 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 4 6 -1.</_>
        <_>14 13 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 3 3 -1.</_>
        <_>14 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 3 6 -1.</_>
        <_>14 14 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 3 8 -1.</_>
        <_>14 16 3 4 2.</_>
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
        <_>15 0 3 4 -1.</_>
        <_>16 0 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 4 11 -1.</_>
        <_>17 1 2 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 2 11 -1.</_>
        <_>16 2 1 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 2 10 -1.</_>
        <_>15 7 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 1 6 -1.</_>
        <_>15 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 4 3 3 -1.</_>
        <_>16 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 4 4 10 -1.</_>
        <_>17 4 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 3 4 -1.</_>
        <_>16 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 3 4 -1.</_>
        <_>16 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 4 13 -1.</_>
        <_>17 7 2 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 3 4 -1.</_>
        <_>15 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 3 6 -1.</_>
        <_>15 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 4 7 -1.</_>
        <_>17 9 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 3 4 -1.</_>
        <_>15 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 2 8 -1.</_>
        <_>15 11 1 4 2.</_>
        <_>16 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 3 3 -1.</_>
        <_>15 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 12 3 6 -1.</_>
        <_>15 14 3 2 3.</_>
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
        <_>16 0 3 1 -1.</_>
        <_>17 0 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 4 1 -1.</_>
        <_>18 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 2 1 -1.</_>
        <_>17 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 2 14 -1.</_>
        <_>16 3 1 7 2.</_>
        <_>17 10 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 3 14 -1.</_>
        <_>17 3 1 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 3 13 -1.</_>
        <_>17 4 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 4 9 -1.</_>
        <_>18 4 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 3 4 -1.</_>
        <_>17 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 3 3 -1.</_>
        <_>17 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 10 3 5 -1.</_>
        <_>17 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 13 4 2 -1.</_>
        <_>16 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 2 2 -1.</_>
        <_>18 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 3 3 -1.</_>
        <_>18 0 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 13 1 2 -1.</_>
        <_>17 14 1 1 2.</_>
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
        <_>18 0 2 2 -1.</_>
        <_>19 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 2 -1.</_>
        <_>18 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 2 1 -1.</_>
        <_>19 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 7 -1.</_>
        <_>19 2 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 13 -1.</_>
        <_>19 2 1 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 2 -1.</_>
        <_>18 3 2 1 2.</_>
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
        <_>18 3 2 5 -1.</_>
        <_>19 3 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 9 2 1 -1.</_>
        <_>19 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 9 2 6 -1.</_>
        <_>18 9 1 3 2.</_>
        <_>19 12 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 11 2 8 -1.</_>
        <_>18 11 1 4 2.</_>
        <_>19 15 1 4 2.</_>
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
    <_>
      <rects>
        <_>18 13 2 2 -1.</_>
        <_>19 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 16 2 2 -1.</_>
        <_>19 16 1 2 2.</_>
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
        <_>19 2 1 2 -1.</_>
        <_>19 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 4 1 4 -1.</_>
        <_>19 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 6 1 12 -1.</_>
        <_>19 10 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 9 1 2 -1.</_>
        <_>19 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 12 1 4 -1.</_>
        <_>19 14 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 13 1 6 -1.</_>
        <_>19 16 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 14 1 4 -1.</_>
        <_>19 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

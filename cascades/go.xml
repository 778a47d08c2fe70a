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
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-0.8913685083389282</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 642 -0.1376093029975891</internalNodes>
          <leafValues>0.7931034564971924 -0.11075569689273834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.40519189834594727</internalNodes>
          <leafValues>0.2152719646692276 -0.7986230850219727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 507 -0.006172463297843933</internalNodes>
          <leafValues>0.6342113614082336 -0.21054452657699585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 0.002457946538925171</internalNodes>
          <leafValues>-0.20489923655986786 0.5808802843093872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.000787343829870224</internalNodes>
          <leafValues>0.3198263347148895 -0.319762647151947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 632 0.08958977460861206</internalNodes>
          <leafValues>0.15128205716609955 -0.8086405396461487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 681 -0.02029605209827423</internalNodes>
          <leafValues>0.565078616142273 -0.18149375915527344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 0.0463024377822876</internalNodes>
          <leafValues>-0.1713588833808899 0.5946846008300781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 586 -0.0020939577370882034</internalNodes>
          <leafValues>0.5570667386054993 -0.16688592731952667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 0.005361840128898621</internalNodes>
          <leafValues>-0.14977826178073883 0.5330100059509277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 0.0007041706703603268</internalNodes>
          <leafValues>-0.14573369920253754 0.5396444797515869</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-0.972341775894165</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 571 -0.275215208530426</internalNodes>
          <leafValues>0.7305389046669006 -0.06143079325556755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.006159733980894089</internalNodes>
          <leafValues>-0.08957967162132263 0.5894803404808044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.00724734365940094</internalNodes>
          <leafValues>0.5413080453872681 -0.15829983353614807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 821 0.06107610464096069</internalNodes>
          <leafValues>0.10256705433130264 -0.8095749020576477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 508 0.02781631052494049</internalNodes>
          <leafValues>-0.18025998771190643 0.5541900992393494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.050759002566337585</internalNodes>
          <leafValues>0.3571360111236572 -0.20756833255290985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 0.01790398359298706</internalNodes>
          <leafValues>-0.31553885340690613 0.2818668484687805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 555 -0.00559983029961586</internalNodes>
          <leafValues>0.4702276885509491 -0.13200345635414124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 784 0.004344381392002106</internalNodes>
          <leafValues>-0.17644326388835907 0.5505620837211609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.09594401717185974</internalNodes>
          <leafValues>0.44176948070526123 -0.1678471565246582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 -0.0006416598334908485</internalNodes>
          <leafValues>0.3846646249294281 -0.12994495034217834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 830 -0.038107216358184814</internalNodes>
          <leafValues>-0.8245343565940857 0.050652433186769485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 746 -0.007934659719467163</internalNodes>
          <leafValues>0.21017692983150482 -0.2530193030834198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 -0.28901898860931396</internalNodes>
          <leafValues>-0.7137547135353088 0.08545971661806107</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.07759669423103333</internalNodes>
          <leafValues>0.28132444620132446 -0.18532954156398773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.06757363677024841</internalNodes>
          <leafValues>0.3814963102340698 -0.15448708832263947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 736 -0.005567433312535286</internalNodes>
          <leafValues>-0.6693238019943237 0.07964906841516495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 0.0005282843485474586</internalNodes>
          <leafValues>-0.16685020923614502 0.3619096279144287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.0015283897519111633</internalNodes>
          <leafValues>0.25301265716552734 -0.21150529384613037</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 -0.005306083709001541</internalNodes>
          <leafValues>0.5035229921340942 -0.11189980804920197</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-0.9794935584068298</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 408 0.16986414790153503</internalNodes>
          <leafValues>-0.05402160808444023 0.6595348715782166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 -0.00497407466173172</internalNodes>
          <leafValues>0.3958931267261505 -0.1229209378361702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 616 -0.022117063403129578</internalNodes>
          <leafValues>0.4418274164199829 -0.19494538009166718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 -0.05693817138671875</internalNodes>
          <leafValues>0.377257764339447 -0.17097052931785583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 0.013457924127578735</internalNodes>
          <leafValues>-0.28016871213912964 0.2373083531856537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 657 -0.00715462863445282</internalNodes>
          <leafValues>0.5083736777305603 -0.15856173634529114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.01265404000878334</internalNodes>
          <leafValues>0.6045911312103271 -0.058749038726091385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 553 -0.024306118488311768</internalNodes>
          <leafValues>0.37456709146499634 -0.1346321403980255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.1226751059293747</internalNodes>
          <leafValues>0.29629823565483093 -0.17608216404914856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 753 -0.020841769874095917</internalNodes>
          <leafValues>-0.7317678332328796 0.08347664028406143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 649 -0.005422919988632202</internalNodes>
          <leafValues>0.4010044038295746 -0.16122256219387054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 643 0.03238938748836517</internalNodes>
          <leafValues>-0.09993971139192581 0.44580668210983276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.006002694368362427</internalNodes>
          <leafValues>0.20318393409252167 -0.19980260729789734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 856 -0.026003390550613403</internalNodes>
          <leafValues>0.3477100431919098 -0.13669739663600922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 776 0.003419460728764534</internalNodes>
          <leafValues>0.08879618346691132 -0.5120027661323547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.05034935474395752</internalNodes>
          <leafValues>-0.11593884229660034 0.3765055537223816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.0018814373761415482</internalNodes>
          <leafValues>0.3147291839122772 -0.11854849010705948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 -0.0015494581311941147</internalNodes>
          <leafValues>0.32363930344581604 -0.12247983366250992</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 730 0.00409892201423645</internalNodes>
          <leafValues>0.07952411472797394 -0.5464632511138916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 902 0.0037312861531972885</internalNodes>
          <leafValues>0.04862437769770622 -0.5786089897155762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 0.0038599856197834015</internalNodes>
          <leafValues>-0.09746619313955307 0.4189746677875519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.002031981945037842</internalNodes>
          <leafValues>-0.4086664915084839 0.09408162534236908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 566 -0.0748731791973114</internalNodes>
          <leafValues>0.41091421246528625 -0.0860728919506073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.07469442486763</internalNodes>
          <leafValues>0.17919006943702698 -0.20576056838035583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 551 -0.03349773585796356</internalNodes>
          <leafValues>0.47759106755256653 -0.08040069788694382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.06624743342399597</internalNodes>
          <leafValues>0.37802794575691223 -0.09563940018415451</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.03538251668214798</internalNodes>
          <leafValues>0.3087070882320404 -0.12296806275844574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 840 -0.00047713518142700195</internalNodes>
          <leafValues>0.17431862652301788 -0.1844770759344101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 905 -0.0009637800976634026</internalNodes>
          <leafValues>-0.3641340732574463 0.09728897362947464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 619 0.0003231419250369072</internalNodes>
          <leafValues>-0.1249380111694336 0.2534697651863098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 906 -0.011662527918815613</internalNodes>
          <leafValues>-0.6504897475242615 0.06041543185710907</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-0.9710501432418823</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 474 0.10238847136497498</internalNodes>
          <leafValues>-0.019191507250070572 0.5519999861717224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 735 0.006144043058156967</internalNodes>
          <leafValues>-0.10370329022407532 0.5216863751411438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 0.002677932381629944</internalNodes>
          <leafValues>-0.13814204931259155 0.38958075642585754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 -0.004765458405017853</internalNodes>
          <leafValues>0.5166285037994385 -0.10334844887256622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 0.001031787134706974</internalNodes>
          <leafValues>-0.10405749082565308 0.4441983699798584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 -0.048903778195381165</internalNodes>
          <leafValues>0.24383042752742767 -0.17675131559371948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 635 0.30329322814941406</internalNodes>
          <leafValues>-0.07410330325365067 0.8336278796195984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.11102238297462463</internalNodes>
          <leafValues>0.27517226338386536 -0.14744769036769867</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 -0.03923620656132698</internalNodes>
          <leafValues>-0.7540512084960938 0.060974717140197754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 0.0075796619057655334</internalNodes>
          <leafValues>-0.11856789141893387 0.3624168634414673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.015097171068191528</internalNodes>
          <leafValues>0.1906675100326538 -0.23644058406352997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 724 0.0030787326395511627</internalNodes>
          <leafValues>0.06339474022388458 -0.5451197028160095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 582 -0.004845593124628067</internalNodes>
          <leafValues>0.2892839312553406 -0.1271314173936844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.004438318312168121</internalNodes>
          <leafValues>-0.1379338949918747 0.33509060740470886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.011780843138694763</internalNodes>
          <leafValues>-0.10935347527265549 0.344058096408844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 871 0.012159064412117004</internalNodes>
          <leafValues>0.05079701170325279 -0.6750640869140625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 618 -0.025772973895072937</internalNodes>
          <leafValues>0.34554535150527954 -0.11805745959281921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 783 0.003207869827747345</internalNodes>
          <leafValues>-0.12386966496706009 0.3733069896697998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.01107468456029892</internalNodes>
          <leafValues>-0.10331776738166809 0.33825552463531494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 0.008905887603759766</internalNodes>
          <leafValues>-0.14920832216739655 0.23736198246479034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 655 -0.012959502637386322</internalNodes>
          <leafValues>-0.5063995718955994 0.07069936394691467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.0035008862614631653</internalNodes>
          <leafValues>-0.15871138870716095 0.21822857856750488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 0.032110899686813354</internalNodes>
          <leafValues>-0.17011024057865143 0.22404469549655914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 -0.0008971486240625381</internalNodes>
          <leafValues>0.22648856043815613 -0.16313663125038147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 -0.007821224629878998</internalNodes>
          <leafValues>0.34890463948249817 -0.11236999928951263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 916 0.015109427273273468</internalNodes>
          <leafValues>0.06016146391630173 -0.6759758591651917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 804 -0.035113342106342316</internalNodes>
          <leafValues>-0.814201295375824 0.032412488013505936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 0.021760545670986176</internalNodes>
          <leafValues>-0.07471981644630432 0.4446116089820862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 0.09602302312850952</internalNodes>
          <leafValues>0.04127160459756851 -0.8214084506034851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.14209073781967163</internalNodes>
          <leafValues>-0.12394575029611588 0.3464597463607788</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.07062513381242752</internalNodes>
          <leafValues>-0.6687548160552979 0.055116601288318634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 851 0.0014102980494499207</internalNodes>
          <leafValues>0.06551829725503922 -0.4755132496356964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 539 0.001267736777663231</internalNodes>
          <leafValues>-0.10596770793199539 0.33151352405548096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.2601788640022278</internalNodes>
          <leafValues>-0.7448965907096863 0.04484960809350014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.08511728048324585</internalNodes>
          <leafValues>0.03944243863224983 -0.6772951483726501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 588 -0.0018457435071468353</internalNodes>
          <leafValues>0.21906425058841705 -0.1374119371175766</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-0.9186925292015076</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 642 -0.22340518236160278</internalNodes>
          <leafValues>0.6401985287666321 0.02095375768840313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0009388178586959839</internalNodes>
          <leafValues>0.19582416117191315 -0.18917891383171082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 708 -0.0024485616013407707</internalNodes>
          <leafValues>0.4221043884754181 -0.09630086272954941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 -0.002086433582007885</internalNodes>
          <leafValues>0.35411539673805237 -0.10751669108867645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 638 -0.04386091232299805</internalNodes>
          <leafValues>0.19970671832561493 -0.1741308718919754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 -0.0022143907845020294</internalNodes>
          <leafValues>0.4692904055118561 -0.07566796988248825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.005431808531284332</internalNodes>
          <leafValues>-0.15819644927978516 0.3186308741569519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.003717273473739624</internalNodes>
          <leafValues>0.389374703168869 -0.08903468400239944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 -0.04751996695995331</internalNodes>
          <leafValues>0.36829936504364014 -0.08360064029693604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 609 0.0342230349779129</internalNodes>
          <leafValues>-0.1406385749578476 0.31514981389045715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 743 -0.0018062908202409744</internalNodes>
          <leafValues>-0.37395143508911133 0.08520399034023285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 0.0010499353520572186</internalNodes>
          <leafValues>-0.0895717665553093 0.35266315937042236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.09364566206932068</internalNodes>
          <leafValues>0.2116464525461197 -0.1785311996936798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.07986810803413391</internalNodes>
          <leafValues>-0.12620657682418823 0.39753589034080505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 880 -0.006124094128608704</internalNodes>
          <leafValues>0.2630210220813751 -0.12175237387418747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.004740983247756958</internalNodes>
          <leafValues>0.3068925440311432 -0.10955177992582321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 924 -0.0022067036479711533</internalNodes>
          <leafValues>0.2570328712463379 -0.11850019544363022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.0020484700798988342</internalNodes>
          <leafValues>0.07378657907247543 -0.45912060141563416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 666 0.01983746886253357</internalNodes>
          <leafValues>0.04753338545560837 -0.593837559223175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 607 -0.010441258549690247</internalNodes>
          <leafValues>-0.3392243981361389 0.08847258985042572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 556 -0.005200199782848358</internalNodes>
          <leafValues>0.255227655172348 -0.11289499700069427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 671 0.03457987308502197</internalNodes>
          <leafValues>-0.12363999336957932 0.24953535199165344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 472 -0.0026277434080839157</internalNodes>
          <leafValues>0.3716151714324951 -0.08231457322835922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 -0.0034547746181488037</internalNodes>
          <leafValues>-0.40271610021591187 0.07906978577375412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 0.07246597111225128</internalNodes>
          <leafValues>0.04505234956741333 -0.6448668837547302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 762 0.03029734641313553</internalNodes>
          <leafValues>0.046717818826436996 -0.5907584428787231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 780 -0.010493297129869461</internalNodes>
          <leafValues>0.47522059082984924 -0.05832657217979431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 625 -0.0010352530516684055</internalNodes>
          <leafValues>-0.3974706828594208 0.06768853962421417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 732 0.008737597614526749</internalNodes>
          <leafValues>0.03719180449843407 -0.6286014318466187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 679 -0.00032020406797528267</internalNodes>
          <leafValues>0.24396029114723206 -0.11306024342775345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.0014042342081665993</internalNodes>
          <leafValues>-0.0891278013586998 0.33886098861694336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.007223047316074371</internalNodes>
          <leafValues>0.30958348512649536 -0.08265037089586258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 0.0009519197046756744</internalNodes>
          <leafValues>-0.08734387159347534 0.33619752526283264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 798 0.008598197251558304</internalNodes>
          <leafValues>0.05017811059951782 -0.6214265823364258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 606 0.018073931336402893</internalNodes>
          <leafValues>0.05640735104680061 -0.4700585901737213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 913 -0.00019734352827072144</internalNodes>
          <leafValues>0.1731211543083191 -0.1742173135280609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.0009253513999283314</internalNodes>
          <leafValues>0.06647194176912308 -0.4510413706302643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.00959882140159607</internalNodes>
          <leafValues>0.22244569659233093 -0.14550389349460602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 729 0.001014016568660736</internalNodes>
          <leafValues>-0.11825558543205261 0.21317975223064423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.0005944743752479553</internalNodes>
          <leafValues>0.13970771431922913 -0.20686854422092438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.003086008131504059</internalNodes>
          <leafValues>0.23405063152313232 -0.12023980915546417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 498 -0.0007105334661900997</internalNodes>
          <leafValues>-0.35257062315940857 0.07858041673898697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 -0.0079965740442276</internalNodes>
          <leafValues>0.19479714334011078 -0.12588278949260712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.029427066445350647</internalNodes>
          <leafValues>0.2767721116542816 -0.11966577172279358</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>62</maxWeakCount>
      <stageThreshold>-1.0130658149719238</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 698 -0.23432029783725739</internalNodes>
          <leafValues>0.6998368501663208 0.04896994307637215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.006424009799957275</internalNodes>
          <leafValues>0.10207733511924744 -0.36445125937461853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.03411661088466644</internalNodes>
          <leafValues>-0.09645702689886093 0.3355737626552582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 785 -0.012456968426704407</internalNodes>
          <leafValues>0.3057371973991394 -0.18030431866645813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.044287875294685364</internalNodes>
          <leafValues>-0.09029606729745865 0.43655702471733093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.007553435862064362</internalNodes>
          <leafValues>0.11200927197933197 -0.3233386278152466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.06344768404960632</internalNodes>
          <leafValues>0.24824258685112 -0.13775020837783813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 738 -0.007760945707559586</internalNodes>
          <leafValues>0.3591623604297638 -0.08285718411207199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 656 -0.040921300649642944</internalNodes>
          <leafValues>0.21173731982707977 -0.1699557900428772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 0.003020625561475754</internalNodes>
          <leafValues>-0.062234822660684586 0.39655742049217224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.04832085967063904</internalNodes>
          <leafValues>0.21708552539348602 -0.1704622209072113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.015105277299880981</internalNodes>
          <leafValues>-0.08034391701221466 0.4974094033241272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.011695750057697296</internalNodes>
          <leafValues>-0.0685117170214653 0.37624984979629517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 -0.0007968107238411903</internalNodes>
          <leafValues>0.28537696599960327 -0.10815375298261642</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 637 0.021609675139188766</internalNodes>
          <leafValues>0.04863401874899864 -0.6813424825668335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 -0.009789183735847473</internalNodes>
          <leafValues>0.2944786846637726 -0.10575535148382187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.5173922777175903</internalNodes>
          <leafValues>-0.07192839682102203 0.3940376937389374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 615 0.0020505860447883606</internalNodes>
          <leafValues>-0.07102350145578384 0.3111366629600525</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 -0.0008222698234021664</internalNodes>
          <leafValues>0.35809484124183655 -0.08603564649820328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 778 -0.018152840435504913</internalNodes>
          <leafValues>-0.6515799164772034 0.04029573127627373</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 -0.05619265139102936</internalNodes>
          <leafValues>-0.7007492780685425 0.028088225051760674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 0.016217917203903198</internalNodes>
          <leafValues>-0.15353712439537048 0.16938941180706024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 -0.017359286546707153</internalNodes>
          <leafValues>0.19718173146247864 -0.16512437164783478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.21037261188030243</internalNodes>
          <leafValues>0.48908036947250366 -0.06046556681394577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.003972179256379604</internalNodes>
          <leafValues>0.058228909969329834 -0.48103979229927063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.013925174251198769</internalNodes>
          <leafValues>0.5948773622512817 -0.04661869630217552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.10200443863868713</internalNodes>
          <leafValues>0.047741446644067764 -0.5810845494270325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.005815576761960983</internalNodes>
          <leafValues>0.4309879541397095 -0.06978306174278259</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.004812203347682953</internalNodes>
          <leafValues>0.09849027544260025 -0.2566976547241211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 -0.03728224337100983</internalNodes>
          <leafValues>0.28804484009742737 -0.08816604316234589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 705 -0.1506824493408203</internalNodes>
          <leafValues>0.23340874910354614 -0.10484668612480164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 0.008069131523370743</internalNodes>
          <leafValues>-0.05858639255166054 0.399142324924469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 734 0.01704941689968109</internalNodes>
          <leafValues>0.041580792516469955 -0.5500062704086304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 919 0.09485854208469391</internalNodes>
          <leafValues>-0.03884683921933174 0.6065930724143982</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 -0.005109897814691067</internalNodes>
          <leafValues>0.5348429679870605 -0.04020065441727638</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.003499295562505722</internalNodes>
          <leafValues>0.3592999279499054 -0.06174873560667038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 -0.08283716440200806</internalNodes>
          <leafValues>-0.7130991816520691 0.032719891518354416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.0021799486130476</internalNodes>
          <leafValues>0.06147836148738861 -0.35366830229759216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 692 0.0019311490468680859</internalNodes>
          <leafValues>0.037476662546396255 -0.5590693950653076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 934 -3.724126145243645e-05</internalNodes>
          <leafValues>0.14916673302650452 -0.17313119769096375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 0.0070845820009708405</internalNodes>
          <leafValues>-0.06770843267440796 0.31588178873062134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.001896178349852562</internalNodes>
          <leafValues>-0.2557910680770874 0.08952359110116959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.5885806083679199</internalNodes>
          <leafValues>-0.9685028195381165 0.018934188410639763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 0.002942025661468506</internalNodes>
          <leafValues>-0.10008127242326736 0.26450106501579285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 529 0.022904787212610245</internalNodes>
          <leafValues>0.035211142152547836 -0.6485340595245361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 512 -0.03560228273272514</internalNodes>
          <leafValues>-0.6582834720611572 0.02892603725194931</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 0.002561807632446289</internalNodes>
          <leafValues>-0.1141120195388794 0.21657200157642365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 305 0.007095471024513245</internalNodes>
          <leafValues>-0.08506573736667633 0.2560219466686249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 0.11586561799049377</internalNodes>
          <leafValues>-0.037032485008239746 0.6232102513313293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 676 -0.005315802991390228</internalNodes>
          <leafValues>0.2169112265110016 -0.11037348955869675</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 857 0.12230771780014038</internalNodes>
          <leafValues>-0.04169450327754021 0.5946155786514282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 748 -0.0051862262189388275</internalNodes>
          <leafValues>-0.4487669765949249 0.05748787522315979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 814 0.00566164031624794</internalNodes>
          <leafValues>0.06373575329780579 -0.3467709422111511</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 670 -0.0028803497552871704</internalNodes>
          <leafValues>-0.23253700137138367 0.10764414817094803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.002098953351378441</internalNodes>
          <leafValues>0.05930904299020767 -0.32543277740478516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.003011200577020645</internalNodes>
          <leafValues>-0.10143055766820908 0.2471112757921219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.0013409759849309921</internalNodes>
          <leafValues>-0.24325715005397797 0.09655814617872238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 0.004730546846985817</internalNodes>
          <leafValues>-0.06006435304880142 0.36791402101516724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 862 0.008836520835757256</internalNodes>
          <leafValues>0.032925065606832504 -0.7233073115348816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 896 -0.00468289852142334</internalNodes>
          <leafValues>0.19633930921554565 -0.11579887568950653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 535 0.000754128210246563</internalNodes>
          <leafValues>-0.07893943786621094 0.2733377516269684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 897 0.0003751451149582863</internalNodes>
          <leafValues>0.10911239683628082 -0.2376670092344284</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>56</maxWeakCount>
      <stageThreshold>-0.8829268217086792</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 794 -0.1815941035747528</internalNodes>
          <leafValues>0.5426497459411621 -0.009708737954497337</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 -0.001278948038816452</internalNodes>
          <leafValues>-0.27170777320861816 0.11660947650671005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 -0.024477168917655945</internalNodes>
          <leafValues>0.2827463150024414 -0.11659648269414902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.09609578549861908</internalNodes>
          <leafValues>0.241952583193779 -0.17979656159877777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 0.01727011799812317</internalNodes>
          <leafValues>-0.15294033288955688 0.17720802128314972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 568 -0.04737590253353119</internalNodes>
          <leafValues>0.49423855543136597 -0.0850287601351738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 876 0.15372508764266968</internalNodes>
          <leafValues>-0.0591011643409729 0.5779170989990234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0004623420536518097</internalNodes>
          <leafValues>0.1156325489282608 -0.22235898673534393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 0.0027970708906650543</internalNodes>
          <leafValues>0.08121565729379654 -0.40124034881591797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.008512459695339203</internalNodes>
          <leafValues>-0.09073147922754288 0.2913597822189331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 -0.005597595125436783</internalNodes>
          <leafValues>0.2914781868457794 -0.11769052594900131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 810 -0.004641435109078884</internalNodes>
          <leafValues>-0.459212988615036 0.05867278575897217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 0.010529503226280212</internalNodes>
          <leafValues>-0.1509067267179489 0.18860524892807007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.0005887392908334732</internalNodes>
          <leafValues>-0.19847461581230164 0.12811383605003357</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 760 0.013950672000646591</internalNodes>
          <leafValues>0.023525577038526535 -0.7563455104827881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 0.0006831875070929527</internalNodes>
          <leafValues>-0.10091453045606613 0.26644253730773926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 617 -0.021887347102165222</internalNodes>
          <leafValues>0.2734259068965912 -0.09528329223394394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 -0.0013726050965487957</internalNodes>
          <leafValues>0.3724403381347656 -0.07177163660526276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.030795365571975708</internalNodes>
          <leafValues>-0.09156983345746994 0.2572605609893799</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.008081067353487015</internalNodes>
          <leafValues>-0.29671770334243774 0.0797516480088234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 531 -0.0763881728053093</internalNodes>
          <leafValues>-0.7830097675323486 0.02571582794189453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 808 -0.0029286742210388184</internalNodes>
          <leafValues>0.16156569123268127 -0.155043825507164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 673 -0.01639312505722046</internalNodes>
          <leafValues>0.21852819621562958 -0.09128286689519882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 0.0008017085492610931</internalNodes>
          <leafValues>0.08532408624887466 -0.2788464426994324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 829 -0.0017876848578453064</internalNodes>
          <leafValues>0.23299282789230347 -0.10592086613178253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 828 0.0006007691845297813</internalNodes>
          <leafValues>-0.11720248311758041 0.24204038083553314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 -0.03390994668006897</internalNodes>
          <leafValues>-0.47076842188835144 0.05079575255513191</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 528 0.005841940641403198</internalNodes>
          <leafValues>-0.14274144172668457 0.17326819896697998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.09566016495227814</internalNodes>
          <leafValues>0.24811294674873352 -0.11342477798461914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 0.0013723373413085938</internalNodes>
          <leafValues>0.07806935161352158 -0.3053909242153168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.36420050263404846</internalNodes>
          <leafValues>0.8932560086250305 -0.025484923273324966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 911 0.011555751785635948</internalNodes>
          <leafValues>0.04073047265410423 -0.6614029407501221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.003284994512796402</internalNodes>
          <leafValues>-0.06239645183086395 0.3459136486053467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.5225659608840942</internalNodes>
          <leafValues>-0.9356399178504944 0.024558454751968384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.08444857597351074</internalNodes>
          <leafValues>-0.09386204183101654 0.28056445717811584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 684 -0.007062405347824097</internalNodes>
          <leafValues>0.21208955347537994 -0.13567523658275604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.0032593123614788055</internalNodes>
          <leafValues>0.259319007396698 -0.06848873198032379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 664 -0.02399958297610283</internalNodes>
          <leafValues>-0.6259885430335999 0.033384621143341064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 -0.0019160732626914978</internalNodes>
          <leafValues>0.31594711542129517 -0.0802118107676506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 -0.016471870243549347</internalNodes>
          <leafValues>-0.6676483750343323 0.033407486975193024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 661 0.005139335989952087</internalNodes>
          <leafValues>0.0704389438033104 -0.2789442837238312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 0.0012264624238014221</internalNodes>
          <leafValues>-0.061821527779102325 0.3263760507106781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 0.0007955110631883144</internalNodes>
          <leafValues>0.067489393055439 -0.3381042778491974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.0027800798416137695</internalNodes>
          <leafValues>-0.10003242641687393 0.20359580218791962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 567 -0.0022366270422935486</internalNodes>
          <leafValues>-0.28111547231674194 0.07273449748754501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.11303354054689407</internalNodes>
          <leafValues>0.520412802696228 -0.04909975081682205</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.009448617696762085</internalNodes>
          <leafValues>0.2698776125907898 -0.07481455057859421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 593 -0.0017637182027101517</internalNodes>
          <leafValues>0.17931170761585236 -0.10950589925050735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 579 -0.015308639034628868</internalNodes>
          <leafValues>-0.5242968797683716 0.042043328285217285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 0.01849629357457161</internalNodes>
          <leafValues>0.025743655860424042 -0.6884133815765381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 483 0.00300496444106102</internalNodes>
          <leafValues>0.07759754359722137 -0.2568396329879761</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.28454381227493286</internalNodes>
          <leafValues>-0.032970961183309555 0.7022358179092407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 737 -0.004215799272060394</internalNodes>
          <leafValues>0.1718687266111374 -0.10183839499950409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 0.0011653145775198936</internalNodes>
          <leafValues>-0.090144082903862 0.24740567803382874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 834 -0.033230625092983246</internalNodes>
          <leafValues>-0.6958327293395996 0.037871409207582474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 887 0.0027443617582321167</internalNodes>
          <leafValues>-0.10380521416664124 0.22253954410552979</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>62</maxWeakCount>
      <stageThreshold>-0.9710171818733215</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 198 -0.11618232727050781</internalNodes>
          <leafValues>0.41184478998184204 -0.014726840890944004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.031017661094665527</internalNodes>
          <leafValues>0.4044337570667267 -0.1032080128788948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.012795373797416687</internalNodes>
          <leafValues>-0.37276607751846313 0.1496342122554779</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.002169668674468994</internalNodes>
          <leafValues>0.20150858163833618 -0.18080396950244904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 944 -0.02321641519665718</internalNodes>
          <leafValues>0.4421854615211487 -0.08204406499862671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 633 -0.017535045742988586</internalNodes>
          <leafValues>0.2817091941833496 -0.11450468003749847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.038581863045692444</internalNodes>
          <leafValues>-0.43351009488105774 0.042213745415210724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 813 -0.0027024000883102417</internalNodes>
          <leafValues>-0.2772655189037323 0.10202931612730026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 -0.006143305450677872</internalNodes>
          <leafValues>0.4147811233997345 -0.06327793747186661</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.0027345679700374603</internalNodes>
          <leafValues>-0.12245596200227737 0.2651154696941376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 496 0.023925676941871643</internalNodes>
          <leafValues>-0.09316176176071167 0.23552660644054413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.0376429557800293</internalNodes>
          <leafValues>0.1995689868927002 -0.18436160683631897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 -0.01739451289176941</internalNodes>
          <leafValues>0.24770432710647583 -0.11772935837507248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 673 0.022731095552444458</internalNodes>
          <leafValues>-0.10981907695531845 0.2788914442062378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 709 -0.002358894795179367</internalNodes>
          <leafValues>0.2285638302564621 -0.12145361304283142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 874 0.013376474380493164</internalNodes>
          <leafValues>0.057376276701688766 -0.6778187155723572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.012745052576065063</internalNodes>
          <leafValues>-0.10924103856086731 0.3112373650074005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.04929782450199127</internalNodes>
          <leafValues>0.16422629356384277 -0.1727011501789093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 -0.0455031618475914</internalNodes>
          <leafValues>-0.7817182540893555 0.02904408797621727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 708 0.0007950318977236748</internalNodes>
          <leafValues>-0.10534437000751495 0.2541762888431549</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.006890974938869476</internalNodes>
          <leafValues>0.23404069244861603 -0.11189470440149307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 0.06897817552089691</internalNodes>
          <leafValues>-0.057490427047014236 0.4585364758968353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 917 0.0011207163333892822</internalNodes>
          <leafValues>0.0751580223441124 -0.35292184352874756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 0.0025410931557416916</internalNodes>
          <leafValues>-0.09875024110078812 0.2504262626171112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 0.1062341034412384</internalNodes>
          <leafValues>0.035980723798274994 -0.756615161895752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 564 -0.0017264317721128464</internalNodes>
          <leafValues>-0.3041277527809143 0.0768582746386528</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 690 0.0005302028730511665</internalNodes>
          <leafValues>0.07340360432863235 -0.311174213886261</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 0.002837546169757843</internalNodes>
          <leafValues>-0.11632438749074936 0.21458443999290466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 526 -0.01406940445303917</internalNodes>
          <leafValues>-0.36973509192466736 0.0674038976430893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 714 0.002320770174264908</internalNodes>
          <leafValues>-0.10440999269485474 0.24868500232696533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 516 -0.005116969347000122</internalNodes>
          <leafValues>0.2648012638092041 -0.10413441807031631</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 0.0056198835372924805</internalNodes>
          <leafValues>-0.1444278508424759 0.17613475024700165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 0.002098245546221733</internalNodes>
          <leafValues>0.07637976855039597 -0.32355374097824097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.016114868223667145</internalNodes>
          <leafValues>0.036349888890981674 -0.5225135684013367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.03561222553253174</internalNodes>
          <leafValues>-0.7977081537246704 0.023440148681402206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.0030889958143234253</internalNodes>
          <leafValues>-0.12533020973205566 0.19127601385116577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 629 -0.048917680978775024</internalNodes>
          <leafValues>0.18873004615306854 -0.12452429533004761</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.00515202060341835</internalNodes>
          <leafValues>0.34669050574302673 -0.06893190741539001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 903 0.015216343104839325</internalNodes>
          <leafValues>0.032990071922540665 -0.7264987826347351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.3463919162750244</internalNodes>
          <leafValues>-0.8694106340408325 0.017983175814151764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.25327152013778687</internalNodes>
          <leafValues>0.7765006422996521 -0.03337589651346207</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.03095012903213501</internalNodes>
          <leafValues>-0.10386402159929276 0.20660586655139923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 686 -0.0016899928450584412</internalNodes>
          <leafValues>-0.26322415471076965 0.0840744823217392</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 660 0.03082888573408127</internalNodes>
          <leafValues>0.038849808275699615 -0.5708150267601013</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.31922656297683716</internalNodes>
          <leafValues>0.021936435252428055 -0.8615062832832336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.0034682899713516235</internalNodes>
          <leafValues>0.22046643495559692 -0.09670210629701614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 477 -0.0026502031832933426</internalNodes>
          <leafValues>0.2934940755367279 -0.07537248730659485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 843 0.0015849778428673744</internalNodes>
          <leafValues>0.061744265258312225 -0.3585805892944336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 946 0.015671279281377792</internalNodes>
          <leafValues>-0.049045857042074203 0.4631785750389099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 -0.02076984941959381</internalNodes>
          <leafValues>0.22396230697631836 -0.09010028094053268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 -0.06874719262123108</internalNodes>
          <leafValues>0.1855468899011612 -0.12834493815898895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 0.05017022788524628</internalNodes>
          <leafValues>-0.05517340078949928 0.45711565017700195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.20698726177215576</internalNodes>
          <leafValues>-0.04216550290584564 0.4731837511062622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.19126737117767334</internalNodes>
          <leafValues>0.028733406215906143 -0.8960191607475281</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 645 0.05750430375337601</internalNodes>
          <leafValues>0.01321385893970728 -0.889237642288208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 590 0.02748464047908783</internalNodes>
          <leafValues>-0.06822708249092102 0.2991001009941101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.05885602533817291</internalNodes>
          <leafValues>0.4117026627063751 -0.045429084450006485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.01300954818725586</internalNodes>
          <leafValues>-0.2611341178417206 0.09336873143911362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 668 -0.006954938173294067</internalNodes>
          <leafValues>-0.27574220299720764 0.07034686952829361</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 720 -0.07700526714324951</internalNodes>
          <leafValues>-0.7851778268814087 0.021875964477658272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 -0.036234185099601746</internalNodes>
          <leafValues>0.2177816927433014 -0.09366491436958313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 0.09237112104892731</internalNodes>
          <leafValues>0.02673685923218727 -0.7372982501983643</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>69</maxWeakCount>
      <stageThreshold>-0.862584114074707</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 537 0.025179751217365265</internalNodes>
          <leafValues>0.0 0.39423078298568726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.007440939545631409</internalNodes>
          <leafValues>-0.07393170148134232 0.39679160714149475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.0069621652364730835</internalNodes>
          <leafValues>0.272916316986084 -0.13326837122440338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 677 -0.027160465717315674</internalNodes>
          <leafValues>0.27603888511657715 -0.09638022631406784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.0011475235223770142</internalNodes>
          <leafValues>0.15914525091648102 -0.16979525983333588</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 941 0.0010706102475523949</internalNodes>
          <leafValues>0.07859637588262558 -0.3721262812614441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 -0.0008796919137239456</internalNodes>
          <leafValues>0.31437093019485474 -0.09227629750967026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.023240141570568085</internalNodes>
          <leafValues>0.41458630561828613 -0.07461518049240112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 757 0.004287358373403549</internalNodes>
          <leafValues>-0.0982467532157898 0.28105518221855164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.0075841136276721954</internalNodes>
          <leafValues>0.06553730368614197 -0.3969278335571289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 543 0.0018030423671007156</internalNodes>
          <leafValues>-0.09389319270849228 0.24018500745296478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 -0.064853236079216</internalNodes>
          <leafValues>0.4662681519985199 -0.05327122285962105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.06281359493732452</internalNodes>
          <leafValues>0.17941229045391083 -0.14110241830348969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.02319318801164627</internalNodes>
          <leafValues>-0.08934387564659119 0.3500601351261139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.005202449858188629</internalNodes>
          <leafValues>0.1319751739501953 -0.19500310719013214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 597 0.012032836675643921</internalNodes>
          <leafValues>0.06312721222639084 -0.37488287687301636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.00934087485074997</internalNodes>
          <leafValues>-0.30395951867103577 0.07220601290464401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 499 0.055820122361183167</internalNodes>
          <leafValues>0.04170362651348114 -0.5249049663543701</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 547 0.001009938307106495</internalNodes>
          <leafValues>-0.0836644396185875 0.24806465208530426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 0.016456782817840576</internalNodes>
          <leafValues>-0.11503524333238602 0.17083890736103058</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 -0.0016812123358249664</internalNodes>
          <leafValues>0.15807288885116577 -0.18968358635902405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 682 -0.048808708786964417</internalNodes>
          <leafValues>0.3627021014690399 -0.04991622269153595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 781 -0.004321575164794922</internalNodes>
          <leafValues>0.25616440176963806 -0.07944639772176743</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 -0.0004348279908299446</internalNodes>
          <leafValues>0.18573229014873505 -0.09973298758268356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 0.00482497364282608</internalNodes>
          <leafValues>-0.10188030451536179 0.18354201316833496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 826 0.0024186279624700546</internalNodes>
          <leafValues>0.06726100295782089 -0.3314288556575775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.02757817506790161</internalNodes>
          <leafValues>0.14255128800868988 -0.14189936220645905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 -0.0060560256242752075</internalNodes>
          <leafValues>-0.2337081879377365 0.08983735740184784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.058870404958724976</internalNodes>
          <leafValues>0.25210314989089966 -0.09677442908287048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 -0.026523739099502563</internalNodes>
          <leafValues>0.11345715820789337 -0.20734475553035736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 803 -0.0025115683674812317</internalNodes>
          <leafValues>0.278743177652359 -0.08691266924142838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 680 -0.004761800169944763</internalNodes>
          <leafValues>0.21200723946094513 -0.09809064865112305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 739 0.003719661384820938</internalNodes>
          <leafValues>-0.0970599576830864 0.22466091811656952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 799 -0.019502172246575356</internalNodes>
          <leafValues>-0.6180581450462341 0.032738834619522095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 -0.033271536231040955</internalNodes>
          <leafValues>-0.4420958459377289 0.03281809017062187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 915 -4.0084123611450195e-06</internalNodes>
          <leafValues>0.13097123801708221 -0.1340140998363495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 0.06789280474185944</internalNodes>
          <leafValues>0.03674176707863808 -0.4969629943370819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.4693923890590668</internalNodes>
          <leafValues>-0.6816607713699341 0.021786058321595192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 627 0.0025913510471582413</internalNodes>
          <leafValues>0.06295367330312729 -0.2890918254852295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.00901283323764801</internalNodes>
          <leafValues>-0.10631732642650604 0.17092931270599365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.0051873475313186646</internalNodes>
          <leafValues>0.25660082697868347 -0.06682869791984558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 0.007828868925571442</internalNodes>
          <leafValues>-0.11218874156475067 0.18292474746704102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 0.011342491954565048</internalNodes>
          <leafValues>0.06602367013692856 -0.30213525891304016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 -0.0012688692659139633</internalNodes>
          <leafValues>0.21927452087402344 -0.11528152972459793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 699 -0.002612603362649679</internalNodes>
          <leafValues>-0.7406110763549805 0.028227459639310837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 652 -0.014093142002820969</internalNodes>
          <leafValues>-0.6279024481773376 0.024402836337685585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 -0.27906298637390137</internalNodes>
          <leafValues>-0.5579962730407715 0.03000771440565586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.12471815198659897</internalNodes>
          <leafValues>-0.8866695761680603 0.018053824082016945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 926 0.028515242040157318</internalNodes>
          <leafValues>-0.04986036568880081 0.41173112392425537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.007352706044912338</internalNodes>
          <leafValues>0.04914383217692375 -0.3998689353466034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.030384480953216553</internalNodes>
          <leafValues>0.1584303230047226 -0.11788193136453629</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 -0.05361735075712204</internalNodes>
          <leafValues>-0.5111612677574158 0.037914469838142395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 515 0.03680066764354706</internalNodes>
          <leafValues>0.03166424483060837 -0.557940661907196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 -0.0027218153700232506</internalNodes>
          <leafValues>0.24232268333435059 -0.09016396850347519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 591 -0.07763132452964783</internalNodes>
          <leafValues>-0.7902393937110901 0.023991262540221214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 561 0.010544093325734138</internalNodes>
          <leafValues>0.026272857561707497 -0.6625105142593384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 -0.005649697035551071</internalNodes>
          <leafValues>0.34316006302833557 -0.06334999948740005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 866 -0.0003018728457391262</internalNodes>
          <leafValues>0.20263291895389557 -0.09088905900716782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 756 -0.0005809348076581955</internalNodes>
          <leafValues>0.13235698640346527 -0.15135832130908966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 583 0.0014971951022744179</internalNodes>
          <leafValues>-0.07482978701591492 0.26773548126220703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 624 0.0015331665053963661</internalNodes>
          <leafValues>0.05951840803027153 -0.2968299686908722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 0.0012127812951803207</internalNodes>
          <leafValues>-0.06309965252876282 0.3155253529548645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 522 -0.0014928393065929413</internalNodes>
          <leafValues>0.19715750217437744 -0.1027604416012764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 0.00287068635225296</internalNodes>
          <leafValues>0.0674956738948822 -0.2686852514743805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.03363285958766937</internalNodes>
          <leafValues>-0.03743169456720352 0.500676155090332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 717 -0.016133461147546768</internalNodes>
          <leafValues>-0.5012312531471252 0.04311303421854973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 0.005593150854110718</internalNodes>
          <leafValues>-0.1427166908979416 0.15567652881145477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 0.4645153880119324</internalNodes>
          <leafValues>-0.02582976222038269 0.7315689921379089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 585 -0.001344773918390274</internalNodes>
          <leafValues>0.18067996203899384 -0.1113840788602829</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>65</maxWeakCount>
      <stageThreshold>-0.8191838264465332</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 253 -0.0036931484937667847</internalNodes>
          <leafValues>-0.16816143691539764 0.2699477970600128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 0.04024951159954071</internalNodes>
          <leafValues>-0.07371904700994492 0.3693830668926239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 0.010182138532400131</internalNodes>
          <leafValues>0.056715626269578934 -0.491127073764801</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 0.009345866739749908</internalNodes>
          <leafValues>0.06605995446443558 -0.4697377681732178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 -0.002513715997338295</internalNodes>
          <leafValues>-0.2989477217197418 0.08368365466594696</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.05962193012237549</internalNodes>
          <leafValues>-0.14590591192245483 0.30529338121414185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 931 0.0403897762298584</internalNodes>
          <leafValues>-0.001389780081808567 0.5323830246925354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 774 0.013624511659145355</internalNodes>
          <leafValues>0.03627677634358406 -0.40493935346603394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 898 0.0030876249074935913</internalNodes>
          <leafValues>0.0731843113899231 -0.3620690405368805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.3862874507904053</internalNodes>
          <leafValues>0.036979079246520996 -0.7978314161300659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.004329245537519455</internalNodes>
          <leafValues>-0.25442901253700256 0.09521448612213135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.04266919195652008</internalNodes>
          <leafValues>0.15975280106067657 -0.2074030488729477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.019921377301216125</internalNodes>
          <leafValues>-0.13823164999485016 0.2199648767709732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 473 -0.0038360804319381714</internalNodes>
          <leafValues>0.2446371465921402 -0.11157099902629852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 580 -0.028763502836227417</internalNodes>
          <leafValues>0.25884607434272766 -0.10649039596319199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.08430302143096924</internalNodes>
          <leafValues>-0.11593284457921982 0.3407202363014221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 -0.005154132843017578</internalNodes>
          <leafValues>0.30160582065582275 -0.09467112272977829</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 0.0017981505952775478</internalNodes>
          <leafValues>0.045511066913604736 -0.5260347127914429</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 0.001479901373386383</internalNodes>
          <leafValues>-0.10338445752859116 0.2037784904241562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 647 0.0027801990509033203</internalNodes>
          <leafValues>-0.12463398277759552 0.1778886765241623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 725 -0.0051457565277814865</internalNodes>
          <leafValues>-0.5227742791175842 0.04848550632596016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 572 0.0017760396003723145</internalNodes>
          <leafValues>0.07164110243320465 -0.2876291275024414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 0.009615108370780945</internalNodes>
          <leafValues>-0.0574706569314003 0.36553525924682617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.0034628938883543015</internalNodes>
          <leafValues>0.26803046464920044 -0.08335170894861221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 0.0029413308948278427</internalNodes>
          <leafValues>0.044766079634428024 -0.4012778103351593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 -0.0014562024734914303</internalNodes>
          <leafValues>0.36532771587371826 -0.05070186033844948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 494 0.014710783958435059</internalNodes>
          <leafValues>-0.12712028622627258 0.14549221098423004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.024940431118011475</internalNodes>
          <leafValues>0.1347617357969284 -0.20840224623680115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 557 -0.007310941815376282</internalNodes>
          <leafValues>0.23731404542922974 -0.09906734526157379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 738 0.006756283342838287</internalNodes>
          <leafValues>-0.07297073304653168 0.2866992652416229</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.06151428818702698</internalNodes>
          <leafValues>0.2028793841600418 -0.11109951138496399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 -0.00082441046833992</internalNodes>
          <leafValues>-0.26343825459480286 0.07962178438901901</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 773 -0.014642078429460526</internalNodes>
          <leafValues>-0.30432385206222534 0.06330101937055588</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 796 -0.0009840242564678192</internalNodes>
          <leafValues>0.18853747844696045 -0.11261720210313797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 827 -0.0016904734075069427</internalNodes>
          <leafValues>0.21602009236812592 -0.0984804555773735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 921 -0.0013580136001110077</internalNodes>
          <leafValues>-0.3412970006465912 0.06479037553071976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 892 -0.0013317195698618889</internalNodes>
          <leafValues>0.24318043887615204 -0.08399321883916855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 811 0.003481931984424591</internalNodes>
          <leafValues>0.08454596251249313 -0.23774214088916779</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 0.0005444129928946495</internalNodes>
          <leafValues>-0.09152083843946457 0.19237199425697327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 685 0.012258343398571014</internalNodes>
          <leafValues>0.04399019479751587 -0.4383077025413513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 775 -0.013959124684333801</internalNodes>
          <leafValues>0.19640511274337769 -0.09738466888666153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 832 0.01640962064266205</internalNodes>
          <leafValues>0.01909065805375576 -0.8378775119781494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 654 -0.0015642400830984116</internalNodes>
          <leafValues>0.17366436123847961 -0.10466737300157547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.002350233495235443</internalNodes>
          <leafValues>-0.18276691436767578 0.0987883135676384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 789 0.009915128350257874</internalNodes>
          <leafValues>0.03139748424291611 -0.490017294883728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.0006700102239847183</internalNodes>
          <leafValues>0.1904841810464859 -0.09164001047611237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.009190395474433899</internalNodes>
          <leafValues>0.0662328451871872 -0.28872179985046387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 0.0018280930817127228</internalNodes>
          <leafValues>-0.101971335709095 0.18253237009048462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.001464211381971836</internalNodes>
          <leafValues>-0.2751256227493286 0.06411997228860855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 863 -0.0023687630891799927</internalNodes>
          <leafValues>0.21753884851932526 -0.07614784687757492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 890 0.012613777071237564</internalNodes>
          <leafValues>0.021283527836203575 -0.8094338774681091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.0050642117857933044</internalNodes>
          <leafValues>0.20436890423297882 -0.08097033947706223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 -0.04484079033136368</internalNodes>
          <leafValues>-0.5452824234962463 0.03395450860261917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 -0.20517054200172424</internalNodes>
          <leafValues>0.18130728602409363 -0.09259980916976929</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.1615408957004547</internalNodes>
          <leafValues>0.4091930687427521 -0.04675788804888725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.006582215428352356</internalNodes>
          <leafValues>-0.08813352882862091 0.19990794360637665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.009499963372945786</internalNodes>
          <leafValues>-0.2833701968193054 0.0637548491358757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 713 0.000729680061340332</internalNodes>
          <leafValues>-0.12478996813297272 0.14951306581497192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 598 -0.0840039774775505</internalNodes>
          <leafValues>-0.5624944567680359 0.029334595426917076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.19357258081436157</internalNodes>
          <leafValues>0.01945294439792633 -0.7992895245552063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.40095585584640503</internalNodes>
          <leafValues>-0.8761624097824097 0.012446840293705463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.0003935759887099266</internalNodes>
          <leafValues>-0.2096867859363556 0.07701626420021057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.0801568329334259</internalNodes>
          <leafValues>0.6229056715965271 -0.02703949809074402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 0.016542300581932068</internalNodes>
          <leafValues>-0.09901943802833557 0.15158532559871674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 -0.003790099173784256</internalNodes>
          <leafValues>0.21355393528938293 -0.09845076501369476</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>78</maxWeakCount>
      <stageThreshold>-0.9141805768013</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 570 -0.35096821188926697</internalNodes>
          <leafValues>0.5568685531616211 0.06800138205289841</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0001192241907119751</internalNodes>
          <leafValues>0.12483029067516327 -0.2089313566684723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 0.05379296839237213</internalNodes>
          <leafValues>-0.06664212048053741 0.3914620578289032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.042009636759757996</internalNodes>
          <leafValues>0.16468659043312073 -0.14528091251850128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 641 -0.0011838730424642563</internalNodes>
          <leafValues>-0.24300964176654816 0.09984766691923141</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 360 0.024781465530395508</internalNodes>
          <leafValues>-0.1952129602432251 0.13059797883033752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.09719040989875793</internalNodes>
          <leafValues>0.45388075709342957 -0.02676066756248474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 0.0008351188153028488</internalNodes>
          <leafValues>-0.09574170410633087 0.26300543546676636</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.0023149140179157257</internalNodes>
          <leafValues>0.273773729801178 -0.11440742015838623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 0.04697011411190033</internalNodes>
          <leafValues>0.07310333102941513 -0.2951239347457886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0036135464906692505</internalNodes>
          <leafValues>0.10449525713920593 -0.21240097284317017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 740 -0.011197835206985474</internalNodes>
          <leafValues>0.21231602132320404 -0.1172967404127121</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 816 0.015219170600175858</internalNodes>
          <leafValues>-0.033084072172641754 0.6409615874290466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.002260148525238037</internalNodes>
          <leafValues>0.1120922639966011 -0.1905294507741928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 623 -0.00394589826464653</internalNodes>
          <leafValues>-0.19778601825237274 0.10181426256895065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 0.003295551985502243</internalNodes>
          <leafValues>0.0838344544172287 -0.22982412576675415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 -0.005383193492889404</internalNodes>
          <leafValues>0.18121419847011566 -0.10535621643066406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.22187888622283936</internalNodes>
          <leafValues>-0.024756886065006256 0.763748049736023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0017799586057662964</internalNodes>
          <leafValues>0.14553187787532806 -0.13602891564369202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 0.013475492596626282</internalNodes>
          <leafValues>-0.11135447770357132 0.184968963265419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 -0.16282013058662415</internalNodes>
          <leafValues>-0.9184499979019165 0.02952737733721733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 0.0009295144118368626</internalNodes>
          <leafValues>-0.0793006494641304 0.23518027365207672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 873 -0.0009743627160787582</internalNodes>
          <leafValues>-0.2735881805419922 0.0770808532834053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 563 0.0029583312571048737</internalNodes>
          <leafValues>0.0787772536277771 -0.2384612113237381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 833 -0.003553035669028759</internalNodes>
          <leafValues>0.3454820215702057 -0.05117115005850792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 -0.00044455891475081444</internalNodes>
          <leafValues>-0.2464483678340912 0.08102443069219589</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 767 -0.001833250280469656</internalNodes>
          <leafValues>-0.37380197644233704 0.052044834941625595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 602 -0.0006960378959774971</internalNodes>
          <leafValues>0.1528492122888565 -0.1387321799993515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 653 0.020909350365400314</internalNodes>
          <leafValues>0.020570335909724236 -0.8174772262573242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.09393459558486938</internalNodes>
          <leafValues>0.35114771127700806 -0.05781811475753784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.00735844299197197</internalNodes>
          <leafValues>0.37663590908050537 -0.04656673222780228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.0007767779752612114</internalNodes>
          <leafValues>0.07562150061130524 -0.254788875579834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 610 0.0009648436680436134</internalNodes>
          <leafValues>-0.07003416121006012 0.24827951192855835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 731 -0.008121653459966183</internalNodes>
          <leafValues>-0.5636080503463745 0.027013378217816353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 -0.0012321509420871735</internalNodes>
          <leafValues>0.301919162273407 -0.06129119545221329</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 611 0.0013447580859065056</internalNodes>
          <leafValues>-0.06231018528342247 0.30454203486442566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 766 -0.09120216965675354</internalNodes>
          <leafValues>0.25964879989624023 -0.07019341737031937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 703 -0.02772381901741028</internalNodes>
          <leafValues>0.13119415938854218 -0.13718193769454956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 497 -0.23540456593036652</internalNodes>
          <leafValues>-0.47723472118377686 0.044307202100753784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 546 -0.023265618830919266</internalNodes>
          <leafValues>-0.5475388169288635 0.034933943301439285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 850 -1.581711694598198e-05</internalNodes>
          <leafValues>0.1466064602136612 -0.15696030855178833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 -0.0015345201827585697</internalNodes>
          <leafValues>-0.4195544123649597 0.04699021577835083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.19505402445793152</internalNodes>
          <leafValues>0.020670948550105095 -0.756165623664856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 674 0.027981609106063843</internalNodes>
          <leafValues>-0.0851859450340271 0.21533682942390442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 695 -0.018705055117607117</internalNodes>
          <leafValues>-0.19671647250652313 0.09484948217868805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 -0.11278942972421646</internalNodes>
          <leafValues>0.5691872239112854 -0.03656691685318947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 868 -0.0037435516715049744</internalNodes>
          <leafValues>0.28780844807624817 -0.057469096034765244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.02746429294347763</internalNodes>
          <leafValues>0.03277796134352684 -0.4976257383823395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 0.0005956096574664116</internalNodes>
          <leafValues>-0.10785561800003052 0.17210623621940613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 727 -0.007955694571137428</internalNodes>
          <leafValues>-0.609648585319519 0.038351722061634064</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 665 0.003063574433326721</internalNodes>
          <leafValues>0.08526934683322906 -0.20019586384296417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 935 0.00270139891654253</internalNodes>
          <leafValues>-0.03144973888993263 0.5431877374649048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 835 -0.008678708225488663</internalNodes>
          <leafValues>0.32190901041030884 -0.0462673157453537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 882 -1.7882324755191803e-05</internalNodes>
          <leafValues>0.14412078261375427 -0.14897312223911285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.0005172155797481537</internalNodes>
          <leafValues>-0.20675747096538544 0.08706926554441452</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 943 -0.000931616872549057</internalNodes>
          <leafValues>0.14860808849334717 -0.1111936867237091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.0015738541260361671</internalNodes>
          <leafValues>-0.06157948076725006 0.28462472558021545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.0032528825104236603</internalNodes>
          <leafValues>-0.04801524057984352 0.37620288133621216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 908 -0.06787510216236115</internalNodes>
          <leafValues>0.36979910731315613 -0.048689696937799454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 -0.030199922621250153</internalNodes>
          <leafValues>-0.41254183650016785 0.04059518501162529</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.009078122675418854</internalNodes>
          <leafValues>-0.0668511912226677 0.2637287676334381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.001506619155406952</internalNodes>
          <leafValues>0.15266792476177216 -0.10415427386760712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 849 -0.004130362533032894</internalNodes>
          <leafValues>-0.48646828532218933 0.04291297122836113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.01141224056482315</internalNodes>
          <leafValues>0.06743457913398743 -0.24820595979690552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.5569708943367004</internalNodes>
          <leafValues>-0.8038511872291565 0.0191953107714653</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 0.0009692301973700523</internalNodes>
          <leafValues>-0.07033010572195053 0.2481711208820343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0034243445843458176</internalNodes>
          <leafValues>0.038635727018117905 -0.43627652525901794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 920 -4.673376679420471e-06</internalNodes>
          <leafValues>0.12032675743103027 -0.12286895513534546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 662 -0.050044454634189606</internalNodes>
          <leafValues>-0.3967052698135376 0.037735436111688614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 432 0.08912304043769836</internalNodes>
          <leafValues>0.019989904016256332 -0.7216173410415649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 0.06709286570549011</internalNodes>
          <leafValues>0.037007369101047516 -0.39802271127700806</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 823 -0.016199247911572456</internalNodes>
          <leafValues>-0.5767828226089478 0.028119461610913277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 904 -0.0030197203159332275</internalNodes>
          <leafValues>0.16320431232452393 -0.09658759087324142</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.0020806454122066498</internalNodes>
          <leafValues>-0.22021016478538513 0.0773724839091301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 752 -0.0022988319396972656</internalNodes>
          <leafValues>-0.19099096953868866 0.0844540148973465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 782 -0.0013648644089698792</internalNodes>
          <leafValues>0.17025762796401978 -0.09808042645454407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.07101079821586609</internalNodes>
          <leafValues>-0.10858199000358582 0.19056107103824615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 704 -0.007772952318191528</internalNodes>
          <leafValues>0.1676083654165268 -0.1143769770860672</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>85</maxWeakCount>
      <stageThreshold>-0.8280174136161804</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 503 -0.41040852665901184</internalNodes>
          <leafValues>0.6425855755805969 0.07742781937122345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.004950273782014847</internalNodes>
          <leafValues>-0.3449086546897888 0.081101194024086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 589 0.0043150559067726135</internalNodes>
          <leafValues>-0.12162069976329803 0.1892106682062149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.06244972348213196</internalNodes>
          <leafValues>0.15715806186199188 -0.13674306869506836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 -0.4273361265659332</internalNodes>
          <leafValues>-0.6872379779815674 0.013237548992037773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 -0.3340272903442383</internalNodes>
          <leafValues>0.5583020448684692 -0.060786012560129166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 626 0.009099900722503662</internalNodes>
          <leafValues>-0.07363506406545639 0.2682000994682312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.006707031279802322</internalNodes>
          <leafValues>0.2853247821331024 -0.058092184364795685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 -0.007311642169952393</internalNodes>
          <leafValues>0.3006027936935425 -0.10066737234592438</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 0.046163372695446014</internalNodes>
          <leafValues>0.05848339572548866 -0.4330318868160248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.007350333034992218</internalNodes>
          <leafValues>-0.0967743992805481 0.19110354781150818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 630 0.0031507499516010284</internalNodes>
          <leafValues>0.05371936783194542 -0.2989112436771393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0011591911315917969</internalNodes>
          <leafValues>0.12972068786621094 -0.13853320479393005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 0.018851809203624725</internalNodes>
          <leafValues>0.0356021411716938 -0.4250175952911377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 836 0.10480499267578125</internalNodes>
          <leafValues>-0.04328906163573265 0.42387843132019043</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 -0.0011558206751942635</internalNodes>
          <leafValues>0.27355509996414185 -0.06747546046972275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.3885250687599182</internalNodes>
          <leafValues>0.7140868306159973 -0.027066662907600403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 -0.0091286301612854</internalNodes>
          <leafValues>-0.2967158257961273 0.07253344357013702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 927 -0.03021100163459778</internalNodes>
          <leafValues>0.3191733658313751 -0.05713440477848053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 -0.011762648820877075</internalNodes>
          <leafValues>-0.337303102016449 0.06311928480863571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 495 -0.020054899156093597</internalNodes>
          <leafValues>0.16672560572624207 -0.13301004469394684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 0.00046016741544008255</internalNodes>
          <leafValues>-0.10283421725034714 0.1740337461233139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 505 -0.0020635798573493958</internalNodes>
          <leafValues>0.19573372602462769 -0.09493231773376465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 891 0.005258094519376755</internalNodes>
          <leafValues>-0.07559423893690109 0.26266008615493774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 538 -0.020663056522607803</internalNodes>
          <leafValues>-0.46967339515686035 0.04108775779604912</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 678 -0.012871354818344116</internalNodes>
          <leafValues>0.1616399735212326 -0.10357668250799179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.02979418635368347</internalNodes>
          <leafValues>0.14891734719276428 -0.14307036995887756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 925 0.008208170533180237</internalNodes>
          <leafValues>-0.10150004923343658 0.2228374481201172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.008973002433776855</internalNodes>
          <leafValues>0.1488998383283615 -0.14074645936489105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 817 0.004024386405944824</internalNodes>
          <leafValues>0.0989784300327301 -0.24910512566566467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 -0.05177408456802368</internalNodes>
          <leafValues>0.20621322095394135 -0.11407985538244247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 894 -0.005521849729120731</internalNodes>
          <leafValues>-0.5238922238349915 0.04074500501155853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.03241676092147827</internalNodes>
          <leafValues>-0.5963471531867981 0.02644730545580387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.006932362914085388</internalNodes>
          <leafValues>-0.10068733990192413 0.19711782038211823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.27699077129364014</internalNodes>
          <leafValues>-0.02863158844411373 0.6298192739486694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.01407298818230629</internalNodes>
          <leafValues>0.06891405582427979 -0.2985036075115204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 932 -1.2338627129793167e-05</internalNodes>
          <leafValues>0.13338734209537506 -0.13525532186031342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 929 -0.0013946425169706345</internalNodes>
          <leafValues>0.23582503199577332 -0.09617883712053299</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 852 0.007442528381943703</internalNodes>
          <leafValues>0.03764122352004051 -0.47233057022094727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.014658775180578232</internalNodes>
          <leafValues>0.343219131231308 -0.05517776310443878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.06372241675853729</internalNodes>
          <leafValues>-0.08172875642776489 0.22836384177207947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 639 -0.016362428665161133</internalNodes>
          <leafValues>0.197171151638031 -0.09535045176744461</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 706 0.007285770028829575</internalNodes>
          <leafValues>-0.06338044255971909 0.353468120098114</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 0.027512401342391968</internalNodes>
          <leafValues>0.03211614117026329 -0.5232579112052917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 893 -0.0033299997448921204</internalNodes>
          <leafValues>0.18812833726406097 -0.10509525239467621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.010537683963775635</internalNodes>
          <leafValues>-0.13614848256111145 0.11890812963247299</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.05488058924674988</internalNodes>
          <leafValues>0.14739906787872314 -0.14463336765766144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 -0.019949529320001602</internalNodes>
          <leafValues>0.45755425095558167 -0.038701657205820084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 769 -0.00030577555298805237</internalNodes>
          <leafValues>0.10695458203554153 -0.16518189013004303</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 825 -0.0016240980476140976</internalNodes>
          <leafValues>-0.21829143166542053 0.08711934834718704</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 554 -0.0012920871376991272</internalNodes>
          <leafValues>0.17249387502670288 -0.09662586450576782</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 791 -0.001241892110556364</internalNodes>
          <leafValues>-0.3631150424480438 0.04698427766561508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 0.5556777715682983</internalNodes>
          <leafValues>0.013325091451406479 -0.9198818206787109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.33314061164855957</internalNodes>
          <leafValues>-0.029312197118997574 0.5993973016738892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.04744488000869751</internalNodes>
          <leafValues>0.1387805938720703 -0.13331270217895508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.009219370782375336</internalNodes>
          <leafValues>-0.05216623470187187 0.30468612909317017</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.004557386040687561</internalNodes>
          <leafValues>-0.08583448827266693 0.21154138445854187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.007015220820903778</internalNodes>
          <leafValues>0.24352048337459564 -0.06826867163181305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 901 0.0020838435739278793</internalNodes>
          <leafValues>0.02657395787537098 -0.6039583086967468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.0077856481075286865</internalNodes>
          <leafValues>0.1457601934671402 -0.10509473830461502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.032385095953941345</internalNodes>
          <leafValues>-0.051283687353134155 0.3000439703464508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.02578721195459366</internalNodes>
          <leafValues>0.036665014922618866 -0.45535707473754883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 935 0.00032212352380156517</internalNodes>
          <leafValues>-0.08099789172410965 0.1948644071817398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 715 0.01608864590525627</internalNodes>
          <leafValues>0.02527843415737152 -0.6179410815238953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.06381542980670929</internalNodes>
          <leafValues>-0.7101880311965942 0.018145278096199036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.05071932077407837</internalNodes>
          <leafValues>0.17440523207187653 -0.09326348453760147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.021579191088676453</internalNodes>
          <leafValues>0.12918448448181152 -0.1489926278591156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 -0.0012014429084956646</internalNodes>
          <leafValues>0.26455962657928467 -0.06204821914434433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 0.05549533665180206</internalNodes>
          <leafValues>0.035399407148361206 -0.44579991698265076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.007205404341220856</internalNodes>
          <leafValues>0.17563436925411224 -0.08713209629058838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0026502199470996857</internalNodes>
          <leafValues>0.0400206558406353 -0.41289374232292175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 0.0011200178414583206</internalNodes>
          <leafValues>-0.060762569308280945 0.2652967870235443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 733 -0.0004898728802800179</internalNodes>
          <leafValues>0.20467865467071533 -0.0696338564157486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 837 -0.0032387543469667435</internalNodes>
          <leafValues>-0.5837007761001587 0.02593720518052578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 621 -0.004676900804042816</internalNodes>
          <leafValues>0.18626724183559418 -0.08293270319700241</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.000813998281955719</internalNodes>
          <leafValues>0.0921650379896164 -0.1594342738389969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 688 -0.0030478499829769135</internalNodes>
          <leafValues>-0.19300198554992676 0.07868541777133942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 -0.10974706709384918</internalNodes>
          <leafValues>0.3702961504459381 -0.046704187989234924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 938 0.0005243327468633652</internalNodes>
          <leafValues>-0.11786657571792603 0.13592523336410522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 854 3.0236318707466125e-05</internalNodes>
          <leafValues>-0.08862747997045517 0.17412737011909485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 838 0.0003537028096616268</internalNodes>
          <leafValues>-0.07881945371627808 0.1876518726348877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.00389670766890049</internalNodes>
          <leafValues>0.020727058872580528 -0.6761264204978943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 885 -0.005241138860583305</internalNodes>
          <leafValues>-0.4885268211364746 0.027205290272831917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 888 -0.006252232939004898</internalNodes>
          <leafValues>0.2591608464717865 -0.07298538088798523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 636 0.0014188140630722046</internalNodes>
          <leafValues>-0.09940710663795471 0.15563254058361053</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>98</maxWeakCount>
      <stageThreshold>-0.8905694484710693</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 225 0.06340262293815613</internalNodes>
          <leafValues>0.016230838373303413 0.3967551589012146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 576 -0.0010792724788188934</internalNodes>
          <leafValues>-0.25869202613830566 0.1091524139046669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 0.0024047940969467163</internalNodes>
          <leafValues>0.07895984500646591 -0.280565470457077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.0019979625940322876</internalNodes>
          <leafValues>0.13531850278377533 -0.1662687063217163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.0027719512581825256</internalNodes>
          <leafValues>0.08529821783304214 -0.24711406230926514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 -0.007151499390602112</internalNodes>
          <leafValues>0.25648319721221924 -0.0770823061466217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 0.024219214916229248</internalNodes>
          <leafValues>0.05263471603393555 -0.34294483065605164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 770 -0.013622425496578217</internalNodes>
          <leafValues>-0.3665755093097687 0.05277208611369133</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.0026511400938034058</internalNodes>
          <leafValues>-0.2740967571735382 0.07226476073265076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 750 0.016756370663642883</internalNodes>
          <leafValues>-0.1248764842748642 0.25579163432121277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.1643761396408081</internalNodes>
          <leafValues>0.052310023456811905 -0.8201241493225098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 683 0.018101297318935394</internalNodes>
          <leafValues>-0.03987857699394226 0.5087412595748901</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 909 -0.000950763002038002</internalNodes>
          <leafValues>0.28917595744132996 -0.0714723989367485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 689 -0.0033938363194465637</internalNodes>
          <leafValues>-0.30983030796051025 0.05642121657729149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 0.00678524374961853</internalNodes>
          <leafValues>-0.05630979686975479 0.32658651471138</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.016720391809940338</internalNodes>
          <leafValues>-0.07953926920890808 0.3142858147621155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.007933851331472397</internalNodes>
          <leafValues>0.3898637294769287 -0.057563669979572296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 0.0020850151777267456</internalNodes>
          <leafValues>0.05557580664753914 -0.421123743057251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 886 0.0031447233632206917</internalNodes>
          <leafValues>-0.05460738763213158 0.35556310415267944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 858 0.10019035637378693</internalNodes>
          <leafValues>-0.04131355509161949 0.4674547612667084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 805 -0.02571605145931244</internalNodes>
          <leafValues>-0.33743125200271606 0.06345339864492416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.0457833930850029</internalNodes>
          <leafValues>0.03269702568650246 -0.5669935345649719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.001809699460864067</internalNodes>
          <leafValues>-0.19823652505874634 0.0838104858994484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 763 0.1280292570590973</internalNodes>
          <leafValues>0.016579274088144302 -0.8387807011604309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 510 0.0013032890856266022</internalNodes>
          <leafValues>-0.08640037477016449 0.1985669583082199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 726 0.012425146996974945</internalNodes>
          <leafValues>0.03466178476810455 -0.630046546459198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 -0.0007667411118745804</internalNodes>
          <leafValues>0.24204324185848236 -0.07565340399742126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 0.11777284741401672</internalNodes>
          <leafValues>0.03384687379002571 -0.6499818563461304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 675 0.0004977434873580933</internalNodes>
          <leafValues>-0.10030506551265717 0.18231257796287537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 -0.0025802254676818848</internalNodes>
          <leafValues>-0.19663991034030914 0.08320300281047821</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 -0.0035623253788799047</internalNodes>
          <leafValues>-0.7762988805770874 0.02069077081978321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 0.00299871526658535</internalNodes>
          <leafValues>-0.07290789484977722 0.24024176597595215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.14081531763076782</internalNodes>
          <leafValues>0.40755102038383484 -0.03949163854122162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.008971400558948517</internalNodes>
          <leafValues>-0.2306639850139618 0.08080857992172241</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.0036713965237140656</internalNodes>
          <leafValues>-0.2111387401819229 0.07314722239971161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 0.0038760341703891754</internalNodes>
          <leafValues>0.040144629776477814 -0.42029085755348206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 0.0008803149685263634</internalNodes>
          <leafValues>-0.07168722152709961 0.23210783302783966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.000436597503721714</internalNodes>
          <leafValues>0.18008261919021606 -0.11364047974348068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.7610032558441162</internalNodes>
          <leafValues>-0.8714957237243652 0.01767163909971714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 0.001246090978384018</internalNodes>
          <leafValues>-0.11719483882188797 0.13274319469928741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.022374816238880157</internalNodes>
          <leafValues>0.05295503884553909 -0.292050838470459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 788 -0.002704404992982745</internalNodes>
          <leafValues>-0.6937292218208313 0.0186940785497427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 812 -0.0005224347114562988</internalNodes>
          <leafValues>0.11795131117105484 -0.12783338129520416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 722 -0.005472049117088318</internalNodes>
          <leafValues>-0.20745110511779785 0.07588169723749161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 628 -0.031755030155181885</internalNodes>
          <leafValues>0.26367536187171936 -0.06328512728214264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.023158125579357147</internalNodes>
          <leafValues>-0.034365661442279816 0.4493350088596344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 912 -0.021956130862236023</internalNodes>
          <leafValues>0.20614972710609436 -0.06689884513616562</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.037305012345314026</internalNodes>
          <leafValues>0.11532533913850784 -0.15754620730876923</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.06912904977798462</internalNodes>
          <leafValues>-0.06344897300004959 0.2315761297941208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.003589075058698654</internalNodes>
          <leafValues>-0.06543413549661636 0.21096810698509216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 712 0.006254903972148895</internalNodes>
          <leafValues>0.06522303074598312 -0.22333866357803345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 603 -0.0046081095933914185</internalNodes>
          <leafValues>0.17147986590862274 -0.09201382100582123</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 928 -0.001008608378469944</internalNodes>
          <leafValues>0.1957893818616867 -0.0699889212846756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.07566714286804199</internalNodes>
          <leafValues>-0.8311789631843567 0.015046020038425922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 933 -0.0011272793635725975</internalNodes>
          <leafValues>0.20267726480960846 -0.07141733914613724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 758 -0.10205770283937454</internalNodes>
          <leafValues>-0.47684967517852783 0.03198607265949249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 631 -0.0671934187412262</internalNodes>
          <leafValues>0.15139062702655792 -0.12742485105991364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 613 -0.004045061767101288</internalNodes>
          <leafValues>-0.19470436871051788 0.07866194099187851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 861 0.000880097970366478</internalNodes>
          <leafValues>-0.05191827192902565 0.3246177136898041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 899 0.0021881870925426483</internalNodes>
          <leafValues>0.06024622172117233 -0.26713764667510986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 923 0.0009139589965343475</internalNodes>
          <leafValues>-0.10588963329792023 0.15641070902347565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 801 -0.00666007399559021</internalNodes>
          <leafValues>-0.3117271959781647 0.05879293754696846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.030846238136291504</internalNodes>
          <leafValues>0.13320954144001007 -0.12911385297775269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 -0.0046563781797885895</internalNodes>
          <leafValues>0.18680235743522644 -0.07933402806520462</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 883 0.009942673146724701</internalNodes>
          <leafValues>0.01972176879644394 -0.7458049654960632</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.003421004628762603</internalNodes>
          <leafValues>-0.8745348453521729 0.01259673573076725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.004661582410335541</internalNodes>
          <leafValues>0.5480485558509827 -0.03020995855331421</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 900 -0.02145114354789257</internalNodes>
          <leafValues>0.3533489406108856 -0.038122713565826416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 -0.0013410598039627075</internalNodes>
          <leafValues>0.10571316629648209 -0.14175887405872345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 697 -0.0029599815607070923</internalNodes>
          <leafValues>-0.1857604831457138 0.10704595595598221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 -0.0010710489004850388</internalNodes>
          <leafValues>0.25886082649230957 -0.05262058228254318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 895 -0.006141457706689835</internalNodes>
          <leafValues>0.19545653462409973 -0.06971421837806702</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 -0.00328119657933712</internalNodes>
          <leafValues>-0.3063943088054657 0.04721033200621605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 907 -0.0038158204406499863</internalNodes>
          <leafValues>-0.3706189692020416 0.04222223907709122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.028106898069381714</internalNodes>
          <leafValues>0.16692732274532318 -0.09206786006689072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 806 0.004800248891115189</internalNodes>
          <leafValues>0.03060321882367134 -0.5176248550415039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.015078216791152954</internalNodes>
          <leafValues>-0.0778638944029808 0.20160233974456787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.0010205507278442383</internalNodes>
          <leafValues>0.10376016795635223 -0.13095124065876007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.022029384970664978</internalNodes>
          <leafValues>-0.05414962396025658 0.2863353192806244</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 -0.0004720166325569153</internalNodes>
          <leafValues>-0.16493460536003113 0.08556722104549408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 754 0.0014297887682914734</internalNodes>
          <leafValues>-0.0702856183052063 0.20677399635314941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 0.02536216378211975</internalNodes>
          <leafValues>-0.08851897716522217 0.16756579279899597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 865 1.5282072126865387e-05</internalNodes>
          <leafValues>-0.13951420783996582 0.12338010221719742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.6751877665519714</internalNodes>
          <leafValues>0.8522353768348694 -0.01787642389535904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.13432654738426208</internalNodes>
          <leafValues>-0.8460925817489624 0.022549105808138847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 841 -0.01752353459596634</internalNodes>
          <leafValues>0.45644256472587585 -0.03487057983875275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 770 0.018702812492847443</internalNodes>
          <leafValues>0.03405602648854256 -0.46405228972435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 0.2368236780166626</internalNodes>
          <leafValues>-0.033087387681007385 0.47730979323387146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 809 -0.034962400794029236</internalNodes>
          <leafValues>-0.34722086787223816 0.043591294437646866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 0.0008825473487377167</internalNodes>
          <leafValues>0.05070437863469124 -0.29537373781204224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 0.016612231731414795</internalNodes>
          <leafValues>-0.09878172725439072 0.14381226897239685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.23945480585098267</internalNodes>
          <leafValues>0.38025298714637756 -0.04148242622613907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 869 -0.0004525952972471714</internalNodes>
          <leafValues>0.2016163170337677 -0.07002241164445877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 759 0.008362319320440292</internalNodes>
          <leafValues>-0.050879884511232376 0.2760719954967499</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 718 -0.007063046097755432</internalNodes>
          <leafValues>-0.17899952828884125 0.09313863515853882</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 755 -0.006677601486444473</internalNodes>
          <leafValues>0.3170728087425232 -0.04652179032564163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 761 -0.0029294192790985107</internalNodes>
          <leafValues>0.1241171658039093 -0.12460685521364212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 881 0.0008021332323551178</internalNodes>
          <leafValues>-0.08435381203889847 0.177639901638031</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>89</maxWeakCount>
      <stageThreshold>-0.8157343864440918</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 468 0.024372681975364685</internalNodes>
          <leafValues>0.022284122183918953 0.3704225420951843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.005420368164777756</internalNodes>
          <leafValues>-0.35727936029434204 0.07888764142990112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.001836998388171196</internalNodes>
          <leafValues>0.05465498939156532 -0.3750212490558624</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 855 0.179236501455307</internalNodes>
          <leafValues>-0.033717501908540726 0.5223882794380188</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.059545695781707764</internalNodes>
          <leafValues>0.4154956042766571 -0.06840912252664566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.09800848364830017</internalNodes>
          <leafValues>-0.4788234531879425 0.04164055734872818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.09754371643066406</internalNodes>
          <leafValues>0.16265682876110077 -0.147345170378685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.018553942441940308</internalNodes>
          <leafValues>0.27134156227111816 -0.08306336402893066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 0.17586371302604675</internalNodes>
          <leafValues>-0.11390043795108795 0.20520712435245514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.00011698901653289795</internalNodes>
          <leafValues>0.1242993101477623 -0.17226387560367584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 764 -0.012346532195806503</internalNodes>
          <leafValues>-0.3269652724266052 0.04256640747189522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.006339244544506073</internalNodes>
          <leafValues>0.09115419536828995 -0.21332506835460663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 0.0018926337361335754</internalNodes>
          <leafValues>0.04750707373023033 -0.394012451171875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 0.0028126537799835205</internalNodes>
          <leafValues>-0.06896429508924484 0.2595244348049164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 867 0.0019588004797697067</internalNodes>
          <leafValues>-0.06715942174196243 0.24929462373256683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 691 0.0029796473681926727</internalNodes>
          <leafValues>0.08035275340080261 -0.24261613190174103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 772 0.003875037655234337</internalNodes>
          <leafValues>0.033016204833984375 -0.35721516609191895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 506 -0.054203540086746216</internalNodes>
          <leafValues>0.20980285108089447 -0.07901163399219513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 -0.0021964693441987038</internalNodes>
          <leafValues>0.307096391916275 -0.061434630304574966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.0044576674699783325</internalNodes>
          <leafValues>0.1068846806883812 -0.15536265075206757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 -0.011734731495380402</internalNodes>
          <leafValues>-0.21845851838588715 0.10601062327623367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 667 -0.004445180296897888</internalNodes>
          <leafValues>-0.23538392782211304 0.0612356923520565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 577 0.011353813111782074</internalNodes>
          <leafValues>-0.10223770141601562 0.1613941192626953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 0.006612736731767654</internalNodes>
          <leafValues>0.06797076016664505 -0.23073230683803558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.22084584832191467</internalNodes>
          <leafValues>0.0170541163533926 -0.8303358554840088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 0.0706017017364502</internalNodes>
          <leafValues>-0.07853926718235016 0.1873449981212616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 -0.04230928421020508</internalNodes>
          <leafValues>0.2102922946214676 -0.09172970056533813</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.00485803559422493</internalNodes>
          <leafValues>-0.05149270221590996 0.2640454173088074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 0.06337609142065048</internalNodes>
          <leafValues>0.01973898336291313 -0.6455926299095154</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 -0.0029646754264831543</internalNodes>
          <leafValues>-0.2135341316461563 0.07165104150772095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.0005375631153583527</internalNodes>
          <leafValues>0.10485681891441345 -0.14452967047691345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 2.1865125745534897e-05</internalNodes>
          <leafValues>-0.09570671617984772 0.16956698894500732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.0009212950244545937</internalNodes>
          <leafValues>0.05738354101777077 -0.2600165605545044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.03191444277763367</internalNodes>
          <leafValues>0.35441264510154724 -0.040622491389513016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.07311078906059265</internalNodes>
          <leafValues>-0.80277019739151 0.017936212942004204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 0.005917966365814209</internalNodes>
          <leafValues>-0.09626231342554092 0.1561388522386551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 599 -0.0006288778968155384</internalNodes>
          <leafValues>0.15673652291297913 -0.0938931331038475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.11742344498634338</internalNodes>
          <leafValues>0.38640865683555603 -0.03865298256278038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 0.01581713557243347</internalNodes>
          <leafValues>-0.13052566349506378 0.125675231218338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 872 -3.07401642203331e-05</internalNodes>
          <leafValues>0.1274847835302353 -0.11596166342496872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 596 -0.01169055700302124</internalNodes>
          <leafValues>-0.21548134088516235 0.07113460451364517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 824 -0.06128834933042526</internalNodes>
          <leafValues>0.6723935008049011 -0.022931674495339394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 711 -0.0027368790470063686</internalNodes>
          <leafValues>0.5394365191459656 -0.0228477381169796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 0.008049439638853073</internalNodes>
          <leafValues>0.035271648317575455 -0.42075031995773315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 -0.006561484187841415</internalNodes>
          <leafValues>0.32773733139038086 -0.04643705487251282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.0005531543865799904</internalNodes>
          <leafValues>-0.17719557881355286 0.07878545671701431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 0.002850845456123352</internalNodes>
          <leafValues>-0.0701189860701561 0.20424291491508484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 859 1.9934028387069702e-05</internalNodes>
          <leafValues>-0.11962059140205383 0.13200487196445465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.311228483915329</internalNodes>
          <leafValues>-0.024005845189094543 0.6008510589599609</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 524 -0.01294630765914917</internalNodes>
          <leafValues>-0.31139981746673584 0.047651007771492004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 702 0.026466190814971924</internalNodes>
          <leafValues>-0.04659014195203781 0.32702845335006714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 870 0.003329942934215069</internalNodes>
          <leafValues>0.03430469334125519 -0.441246896982193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.006810524966567755</internalNodes>
          <leafValues>0.6655238270759583 -0.019796909764409065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 831 0.0873904824256897</internalNodes>
          <leafValues>0.01428228709846735 -0.9415110945701599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.010660909116268158</internalNodes>
          <leafValues>0.17599500715732574 -0.08374553173780441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 -0.02075423300266266</internalNodes>
          <leafValues>0.1281682252883911 -0.14503850042819977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.03293311595916748</internalNodes>
          <leafValues>0.15845730900764465 -0.09756994247436523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.0007196366786956787</internalNodes>
          <leafValues>0.1146019697189331 -0.12371460348367691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.011347785592079163</internalNodes>
          <leafValues>0.05282074585556984 -0.2902623414993286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 741 0.015719346702098846</internalNodes>
          <leafValues>-0.042573921382427216 0.34409981966018677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.001559903845191002</internalNodes>
          <leafValues>0.04612285643815994 -0.30866554379463196</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 -0.051545992493629456</internalNodes>
          <leafValues>0.3300004005432129 -0.045046981424093246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 877 0.037595584988594055</internalNodes>
          <leafValues>0.02111603133380413 -0.7185168266296387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 815 0.0024917535483837128</internalNodes>
          <leafValues>-0.07135212421417236 0.19319801032543182</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 784 0.01110239326953888</internalNodes>
          <leafValues>-0.04779487103223801 0.31712663173675537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 745 0.021199248731136322</internalNodes>
          <leafValues>-0.08012156188488007 0.18911679089069366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 -0.19425460696220398</internalNodes>
          <leafValues>-0.7566497325897217 0.018665524199604988</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.0006675850600004196</internalNodes>
          <leafValues>0.0713888630270958 -0.22730638086795807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.003615237772464752</internalNodes>
          <leafValues>-0.12276376783847809 0.15161584317684174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.014760490506887436</internalNodes>
          <leafValues>0.30580613017082214 -0.05382435396313667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 800 0.0002683233469724655</internalNodes>
          <leafValues>-0.11118259280920029 0.13019587099552155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.0004774630069732666</internalNodes>
          <leafValues>0.08293955773115158 -0.162225604057312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.012716107070446014</internalNodes>
          <leafValues>0.017018405720591545 -0.8997032046318054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 534 0.0015345029532909393</internalNodes>
          <leafValues>-0.07301502674818039 0.21864336729049683</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 721 -0.007587522268295288</internalNodes>
          <leafValues>-0.18820831179618835 0.07273108512163162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 846 0.008260652422904968</internalNodes>
          <leafValues>0.03367483615875244 -0.4061528742313385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 918 0.019595637917518616</internalNodes>
          <leafValues>-0.06371845304965973 0.23547954857349396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.355121910572052</internalNodes>
          <leafValues>-0.4520055651664734 0.03710675612092018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 878 0.0014384929090738297</internalNodes>
          <leafValues>0.06066912040114403 -0.25578364729881287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.03730166703462601</internalNodes>
          <leafValues>-0.3169384300708771 0.043839938938617706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.10670910775661469</internalNodes>
          <leafValues>0.3002479672431946 -0.04392723739147186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 819 -2.6487745344638824e-05</internalNodes>
          <leafValues>0.14957232773303986 -0.10168123990297318</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 786 0.05784401297569275</internalNodes>
          <leafValues>-0.02445935271680355 0.5051144361495972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 937 0.0015365015715360641</internalNodes>
          <leafValues>-0.06283682584762573 0.25682035088539124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 936 -0.0014088135212659836</internalNodes>
          <leafValues>0.19237196445465088 -0.08288998156785965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 622 0.0016756001859903336</internalNodes>
          <leafValues>0.05555008724331856 -0.26592710614204407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 787 -0.0024538920260965824</internalNodes>
          <leafValues>0.4874619245529175 -0.03624168783426285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 -0.006762467324733734</internalNodes>
          <leafValues>-0.21216930449008942 0.07505147904157639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 723 -0.00188785744830966</internalNodes>
          <leafValues>-0.4299186170101166 0.033138442784547806</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-0.923142671585083</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 793 -0.14924585819244385</internalNodes>
          <leafValues>0.5173410177230835 0.07494795322418213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 0.0016033761203289032</internalNodes>
          <leafValues>0.09801038354635239 -0.24114951491355896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.00849149376153946</internalNodes>
          <leafValues>0.06591243296861649 -0.3088822364807129</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 818 0.0023558735847473145</internalNodes>
          <leafValues>0.0662696436047554 -0.28698059916496277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 -0.09314849972724915</internalNodes>
          <leafValues>0.2877923548221588 -0.05541026592254639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.017807703465223312</internalNodes>
          <leafValues>0.5634486675262451 -0.03239951655268669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 765 0.006643954664468765</internalNodes>
          <leafValues>0.03714746981859207 -0.34854838252067566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 669 0.0048442743718624115</internalNodes>
          <leafValues>0.056125856935977936 -0.3446820080280304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 -0.001390073448419571</internalNodes>
          <leafValues>-0.23015159368515015 0.07735005766153336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 565 0.03389956057071686</internalNodes>
          <leafValues>-0.14340642094612122 0.211856871843338</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 -0.04145665466785431</internalNodes>
          <leafValues>0.19490331411361694 -0.0975172221660614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 634 -0.16278275847434998</internalNodes>
          <leafValues>-0.4360155761241913 0.027703678235411644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.003878280520439148</internalNodes>
          <leafValues>-0.13980507850646973 0.12448044866323471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 0.01901547983288765</internalNodes>
          <leafValues>0.07194788008928299 -0.30735933780670166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.0523991584777832</internalNodes>
          <leafValues>-0.0898929312825203 0.18596531450748444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.03633379936218262</internalNodes>
          <leafValues>0.20227476954460144 -0.07824339717626572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.007228165864944458</internalNodes>
          <leafValues>0.2440594881772995 -0.061915334314107895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.011375095695257187</internalNodes>
          <leafValues>0.32268914580345154 -0.058394964784383774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.002533137798309326</internalNodes>
          <leafValues>0.10885068774223328 -0.13875369727611542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.19266167283058167</internalNodes>
          <leafValues>0.17672055959701538 -0.11456508934497833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 710 -0.009649552404880524</internalNodes>
          <leafValues>0.24493156373500824 -0.06438543647527695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 648 0.009191945195198059</internalNodes>
          <leafValues>-0.09844739735126495 0.17983151972293854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 842 0.04366201162338257</internalNodes>
          <leafValues>-0.07150162011384964 0.22336311638355255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 716 -0.005296844989061356</internalNodes>
          <leafValues>-0.3739258348941803 0.04336849972605705</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 509 -0.1305258572101593</internalNodes>
          <leafValues>0.31574347615242004 -0.0506310872733593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.20002728700637817</internalNodes>
          <leafValues>-0.021727630868554115 0.7923847436904907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 -0.00810576044023037</internalNodes>
          <leafValues>0.32040414214134216 -0.044045012444257736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 -0.0006201742216944695</internalNodes>
          <leafValues>-0.18046335875988007 0.07643131911754608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 820 0.001891694962978363</internalNodes>
          <leafValues>0.045595794916152954 -0.3442193567752838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 601 -0.0004698457196354866</internalNodes>
          <leafValues>0.18967027962207794 -0.07951553910970688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 493 -0.029604749754071236</internalNodes>
          <leafValues>0.48944756388664246 -0.03290535509586334</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.15192417800426483</internalNodes>
          <leafValues>-0.4495532810688019 0.036245331168174744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 0.0011637620627880096</internalNodes>
          <leafValues>-0.06080065295100212 0.23963893949985504</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.0036185169592499733</internalNodes>
          <leafValues>0.03831292688846588 -0.3866247236728668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 0.02091008424758911</internalNodes>
          <leafValues>-0.1051977276802063 0.15672387182712555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 -0.012031622231006622</internalNodes>
          <leafValues>-0.32749781012535095 0.043120332062244415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 -0.0007439320906996727</internalNodes>
          <leafValues>0.20112979412078857 -0.07377055287361145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.12016429007053375</internalNodes>
          <leafValues>0.021505817770957947 -0.6612935662269592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 594 -0.011045560240745544</internalNodes>
          <leafValues>-0.2527434229850769 0.048361241817474365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 518 0.013392224907875061</internalNodes>
          <leafValues>0.05658300593495369 -0.27110233902931213</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 888 0.0032713674008846283</internalNodes>
          <leafValues>-0.08036824315786362 0.16260507702827454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 884 -0.003074929118156433</internalNodes>
          <leafValues>0.19741959869861603 -0.08401455730199814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 889 0.008684532716870308</internalNodes>
          <leafValues>0.03899813070893288 -0.42112165689468384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.0015477053821086884</internalNodes>
          <leafValues>0.16529780626296997 -0.0844356119632721</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.005570963025093079</internalNodes>
          <leafValues>-0.10400018841028214 0.139108806848526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.01627989113330841</internalNodes>
          <leafValues>0.2052006721496582 -0.09109148383140564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 853 -0.0011772233992815018</internalNodes>
          <leafValues>-0.2168896347284317 0.07472453266382217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 -0.0004668436013162136</internalNodes>
          <leafValues>0.18345338106155396 -0.07501710951328278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 672 0.0003530699759721756</internalNodes>
          <leafValues>-0.10417161136865616 0.17889873683452606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.00414042454212904</internalNodes>
          <leafValues>-0.8585993647575378 0.018676966428756714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 0.04394921660423279</internalNodes>
          <leafValues>-0.07027603685855865 0.21993379294872284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 -0.002123067155480385</internalNodes>
          <leafValues>0.1681383103132248 -0.10483458638191223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.010683149099349976</internalNodes>
          <leafValues>0.19223101437091827 -0.08006180822849274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 792 -0.0006774663925170898</internalNodes>
          <leafValues>0.10325334221124649 -0.148906871676445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 875 -0.008264479227364063</internalNodes>
          <leafValues>-0.41853073239326477 0.032025858759880066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.4182503819465637</internalNodes>
          <leafValues>-0.4969962537288666 0.02434098720550537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 -0.0246274471282959</internalNodes>
          <leafValues>0.19928812980651855 -0.08224353939294815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 620 0.018419750034809113</internalNodes>
          <leafValues>0.02279876545071602 -0.6055309176445007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 777 -0.00586405023932457</internalNodes>
          <leafValues>-0.24498623609542847 0.055749814957380295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 747 -0.01851697266101837</internalNodes>
          <leafValues>0.21225416660308838 -0.06988345831632614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 930 -0.016999106854200363</internalNodes>
          <leafValues>0.36609581112861633 -0.04527793079614639</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.0056314170360565186</internalNodes>
          <leafValues>0.10826331377029419 -0.1356072872877121</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.03443419933319092</internalNodes>
          <leafValues>0.15210862457752228 -0.09406711161136627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.041252896189689636</internalNodes>
          <leafValues>0.29583048820495605 -0.059711869806051254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 663 0.000441528856754303</internalNodes>
          <leafValues>-0.11534745991230011 0.11460348218679428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 687 -0.0032642288133502007</internalNodes>
          <leafValues>-0.34474968910217285 0.037862617522478104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.000989522784948349</internalNodes>
          <leafValues>-0.15675613284111023 0.09307771921157837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.3594282269477844</internalNodes>
          <leafValues>0.01690549962222576 -0.8601686358451843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.005865791812539101</internalNodes>
          <leafValues>0.2756126821041107 -0.049221258610486984</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 701 -0.08512832969427109</internalNodes>
          <leafValues>-0.4800724983215332 0.025515643879771233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 910 0.0002991603687405586</internalNodes>
          <leafValues>-0.08868500590324402 0.16848589479923248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 939 0.02169663831591606</internalNodes>
          <leafValues>-0.018757902085781097 0.7368562817573547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 742 0.0013692378997802734</internalNodes>
          <leafValues>0.06140948086977005 -0.23584312200546265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 681 -0.012911468744277954</internalNodes>
          <leafValues>0.1796765923500061 -0.09935054928064346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 942 -0.028127461671829224</internalNodes>
          <leafValues>0.21013250946998596 -0.06942762434482574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 0.005780186504125595</internalNodes>
          <leafValues>-0.06707312166690826 0.1962922364473343</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 922 -0.0008719544857740402</internalNodes>
          <leafValues>-0.20037208497524261 0.06998778879642487</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 550 -0.036638811230659485</internalNodes>
          <leafValues>-0.6090003252029419 0.02065647393465042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.001746754627674818</internalNodes>
          <leafValues>0.02690773643553257 -0.5451931953430176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 879 -0.004236549139022827</internalNodes>
          <leafValues>0.1361021101474762 -0.09562378376722336</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 707 0.009711962193250656</internalNodes>
          <leafValues>-0.05173458904027939 0.2745800316333771</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 658 0.003372732549905777</internalNodes>
          <leafValues>-0.07487557083368301 0.16869111359119415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 802 0.011425904929637909</internalNodes>
          <leafValues>0.04719998314976692 -0.3323933184146881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 640 0.006189551204442978</internalNodes>
          <leafValues>0.04010850563645363 -0.36330053210258484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.0734160840511322</internalNodes>
          <leafValues>0.26776206493377686 -0.059025608003139496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.05634046345949173</internalNodes>
          <leafValues>0.3870374858379364 -0.03593311831355095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.1496271938085556</internalNodes>
          <leafValues>-0.8462450504302979 0.020374543964862823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 0.004819616675376892</internalNodes>
          <leafValues>0.030352488160133362 -0.41485777497291565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 864 0.0009284159168601036</internalNodes>
          <leafValues>0.06567876040935516 -0.19551117718219757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 866 -0.0004280954599380493</internalNodes>
          <leafValues>0.19176338613033295 -0.07609580457210541</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 779 -0.006756355985999107</internalNodes>
          <leafValues>0.29099607467651367 -0.0447884239256382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 771 -0.01929575949907303</internalNodes>
          <leafValues>-0.2338068187236786 0.057297974824905396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 -0.025332942605018616</internalNodes>
          <leafValues>0.11576175689697266 -0.13625426590442657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 -0.0013588536530733109</internalNodes>
          <leafValues>0.17103485763072968 -0.08116424083709717</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 659 0.0032513216137886047</internalNodes>
          <leafValues>-0.08212769776582718 0.1583973467350006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 646 -0.007876403629779816</internalNodes>
          <leafValues>0.14187853038311005 -0.08800060302019119</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 700 -0.0025225579738616943</internalNodes>
          <leafValues>-0.18921156227588654 0.07700390368700027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.09764563292264938</internalNodes>
          <leafValues>0.5776459574699402 -0.02387584187090397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.010101109743118286</internalNodes>
          <leafValues>0.16956159472465515 -0.07322464138269424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.11572957038879395</internalNodes>
          <leafValues>-0.04714816063642502 0.3038080930709839</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-0.8302305936813354</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 175 0.10576111078262329</internalNodes>
          <leafValues>0.05160744488239288 0.37355372309684753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 0.0017279013991355896</internalNodes>
          <leafValues>0.0825495645403862 -0.2462574988603592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.004830211400985718</internalNodes>
          <leafValues>-0.40674808621406555 0.04722921550273895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.001748308539390564</internalNodes>
          <leafValues>0.05820105969905853 -0.29859259724617004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 511 0.0019519440829753876</internalNodes>
          <leafValues>-0.07880882918834686 0.26143553853034973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 -0.003787526860833168</internalNodes>
          <leafValues>0.27582722902297974 -0.08538206666707993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 532 -5.146581679582596e-05</internalNodes>
          <leafValues>0.13697737455368042 -0.18334640562534332</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 -0.08505397289991379</internalNodes>
          <leafValues>-0.3989894390106201 0.06070795655250549</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 847 0.005827508866786957</internalNodes>
          <leafValues>-0.07097151130437851 0.25020530819892883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 822 -0.05415910482406616</internalNodes>
          <leafValues>0.17457951605319977 -0.0958794429898262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 845 -0.011914238333702087</internalNodes>
          <leafValues>0.19297122955322266 -0.12373101711273193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 848 0.003219936043024063</internalNodes>
          <leafValues>0.10532329976558685 -0.2410276085138321</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 790 -0.0030348896980285645</internalNodes>
          <leafValues>-0.24752214550971985 0.05020749941468239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 -0.0008743079379200935</internalNodes>
          <leafValues>0.20491090416908264 -0.07036516070365906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 844 -0.003989860415458679</internalNodes>
          <leafValues>0.3023521900177002 -0.05408325046300888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 0.0030502481386065483</internalNodes>
          <leafValues>0.025369973853230476 -0.4829726219177246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.004343297332525253</internalNodes>
          <leafValues>-0.04555623605847359 0.32151925563812256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 0.000360867939889431</internalNodes>
          <leafValues>-0.100747250020504 0.18146923184394836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 -0.001280520111322403</internalNodes>
          <leafValues>0.12350603193044662 -0.12844231724739075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.002057058736681938</internalNodes>
          <leafValues>-0.26202094554901123 0.06260708719491959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 940 -3.056740388274193e-05</internalNodes>
          <leafValues>0.12794332206249237 -0.12154656648635864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 719 0.012874037027359009</internalNodes>
          <leafValues>0.054636042565107346 -0.308014839887619</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 945 0.015192069113254547</internalNodes>
          <leafValues>-0.04518349841237068 0.36936643719673157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 0.0448652058839798</internalNodes>
          <leafValues>0.04845866933465004 -0.3652300536632538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.013562694191932678</internalNodes>
          <leafValues>0.16669519245624542 -0.11635439842939377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.004789665341377258</internalNodes>
          <leafValues>0.1943945586681366 -0.08743258565664291</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 455 -0.02222023904323578</internalNodes>
          <leafValues>-0.3759266138076782 0.057880889624357224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 -2.4627894163131714e-05</internalNodes>
          <leafValues>0.13240624964237213 -0.12090310454368591</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 600 -0.0003521442413330078</internalNodes>
          <leafValues>0.15957146883010864 -0.10752531886100769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.010807327926158905</internalNodes>
          <leafValues>-0.10189105570316315 0.15777695178985596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.03744693845510483</internalNodes>
          <leafValues>0.05150776356458664 -0.3982192873954773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.010043804533779621</internalNodes>
          <leafValues>0.017138304188847542 -0.7016834616661072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 651 0.013858575373888016</internalNodes>
          <leafValues>0.020853811874985695 -0.6838517189025879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.0007447237148880959</internalNodes>
          <leafValues>-0.2756733298301697 0.06473412364721298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 -0.0015692496672272682</internalNodes>
          <leafValues>0.2914564907550812 -0.04989521950483322</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 768 0.006324879825115204</internalNodes>
          <leafValues>0.05621156841516495 -0.2657555341720581</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 0.004601754248142242</internalNodes>
          <leafValues>-0.07068150490522385 0.22753465175628662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.028856933116912842</internalNodes>
          <leafValues>-0.11313681304454803 0.13582581281661987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 0.0017509907484054565</internalNodes>
          <leafValues>-0.07875024527311325 0.1845906674861908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.02126370370388031</internalNodes>
          <leafValues>0.10546013712882996 -0.14667750895023346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 541 -0.001541227102279663</internalNodes>
          <leafValues>0.19013896584510803 -0.08451460301876068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.0035475771874189377</internalNodes>
          <leafValues>0.03317570313811302 -0.470103919506073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 -0.0005281269550323486</internalNodes>
          <leafValues>0.1742507815361023 -0.09098847210407257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 -0.0233992300927639</internalNodes>
          <leafValues>-0.5352210998535156 0.02348977141082287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 0.02756519988179207</internalNodes>
          <leafValues>0.016608912497758865 -0.7950165271759033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 0.002656419761478901</internalNodes>
          <leafValues>-0.03785278648138046 0.45659273862838745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 0.026831835508346558</internalNodes>
          <leafValues>-0.065621018409729 0.21601195633411407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 797 -0.0018377937376499176</internalNodes>
          <leafValues>-0.3177454471588135 0.04649868607521057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 -0.001885814592242241</internalNodes>
          <leafValues>-0.31563088297843933 0.04587433487176895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.011592065915465355</internalNodes>
          <leafValues>0.544708251953125 -0.028355013579130173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 751 -2.927752211689949e-05</internalNodes>
          <leafValues>0.11924375593662262 -0.12074560672044754</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 749 -0.0012340769171714783</internalNodes>
          <leafValues>0.1435219645500183 -0.1040816605091095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 490 -0.07381497323513031</internalNodes>
          <leafValues>0.28548622131347656 -0.060800086706876755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.01152735948562622</internalNodes>
          <leafValues>-0.15500804781913757 0.0914294496178627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.18925029039382935</internalNodes>
          <leafValues>0.3310668468475342 -0.04493723064661026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 604 -0.0009223520755767822</internalNodes>
          <leafValues>0.09776002913713455 -0.14165125787258148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 605 -0.010854676365852356</internalNodes>
          <leafValues>-0.20474572479724884 0.07842626422643661</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 592 0.0004600146785378456</internalNodes>
          <leafValues>-0.07384921610355377 0.18465009331703186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 0.0010702591389417648</internalNodes>
          <leafValues>-0.07373803853988647 0.19706057012081146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 -0.021917611360549927</internalNodes>
          <leafValues>-0.35473883152008057 0.04164034128189087</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 614 0.0011123763397336006</internalNodes>
          <leafValues>-0.059684868901968 0.25951701402664185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.0027538142167031765</internalNodes>
          <leafValues>-0.45580944418907166 0.034944597631692886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 545 0.07773950695991516</internalNodes>
          <leafValues>0.018829962238669395 -0.7102354168891907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.01314951479434967</internalNodes>
          <leafValues>-0.3024119436740875 0.038641635328531265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 693 -0.001634672749787569</internalNodes>
          <leafValues>-0.37078166007995605 0.03534156456589699</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 694 -0.00031301937997341156</internalNodes>
          <leafValues>0.1214289590716362 -0.12422911077737808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.0039526186883449554</internalNodes>
          <leafValues>0.31912580132484436 -0.04062420129776001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 644 -0.0014648102223873138</internalNodes>
          <leafValues>0.20392842590808868 -0.05945095792412758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 0.019836455583572388</internalNodes>
          <leafValues>0.05974802002310753 -0.21106868982315063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 0.005270287394523621</internalNodes>
          <leafValues>-0.10570062696933746 0.12035570293664932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 0.0017232559621334076</internalNodes>
          <leafValues>-0.07894324511289597 0.173247829079628</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 559 0.0006481562741100788</internalNodes>
          <leafValues>0.054130446165800095 -0.25202372670173645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 860 -2.17510387301445e-05</internalNodes>
          <leafValues>0.10713665187358856 -0.11971952766180038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.07917080074548721</internalNodes>
          <leafValues>-0.7981836795806885 0.015049763955175877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 542 0.0021280422806739807</internalNodes>
          <leafValues>-0.08621730655431747 0.15722189843654633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 612 0.01586662232875824</internalNodes>
          <leafValues>-0.08556763827800751 0.17387667298316956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 650 -0.0038369372487068176</internalNodes>
          <leafValues>0.17660938203334808 -0.08596397936344147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 595 0.008367680013179779</internalNodes>
          <leafValues>0.05643698200583458 -0.224040225148201</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 500 0.08657081425189972</internalNodes>
          <leafValues>0.02987854555249214 -0.42944735288619995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 536 -0.013489946722984314</internalNodes>
          <leafValues>0.18335601687431335 -0.08353739976882935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 744 -0.003717981278896332</internalNodes>
          <leafValues>-0.1608397662639618 0.08003570139408112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 696 0.050968773663043976</internalNodes>
          <leafValues>-0.027465641498565674 0.5617336630821228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.022123228758573532</internalNodes>
          <leafValues>-0.5190072059631348 0.027447424829006195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 914 -1.295795664191246e-05</internalNodes>
          <leafValues>0.1153433620929718 -0.11786039918661118</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 0.037536948919296265</internalNodes>
          <leafValues>-0.07922061532735825 0.17551098763942719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 866 -2.222880721092224e-05</internalNodes>
          <leafValues>0.11846573650836945 -0.11703448742628098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.007458284497261047</internalNodes>
          <leafValues>-0.06718380004167557 0.18665200471878052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.06846538931131363</internalNodes>
          <leafValues>-0.38783690333366394 0.03939228504896164</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 0.005609292536973953</internalNodes>
          <leafValues>-0.04833916947245598 0.3098694682121277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 484 -0.0065682679414749146</internalNodes>
          <leafValues>-0.1810431331396103 0.07871497422456741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.02673378214240074</internalNodes>
          <leafValues>0.45830389857292175 -0.033425964415073395</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.012478258460760117</internalNodes>
          <leafValues>-0.6819432973861694 0.02356196939945221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 795 -0.002220470691099763</internalNodes>
          <leafValues>-0.5480570197105408 0.02069774456322193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.07409080862998962</internalNodes>
          <leafValues>0.1561802178621292 -0.08110511302947998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.022576957941055298</internalNodes>
          <leafValues>0.19042837619781494 -0.06881588697433472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 608 -0.0026789307594299316</internalNodes>
          <leafValues>0.24619536101818085 -0.05635920912027359</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 -0.007826924324035645</internalNodes>
          <leafValues>-0.19591620564460754 0.07644452154636383</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 728 -0.013119082897901535</internalNodes>
          <leafValues>-0.4779819846153259 0.027077173814177513</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 839 -0.07310976088047028</internalNodes>
          <leafValues>0.4426792860031128 -0.03479965031147003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 807 0.002172958105802536</internalNodes>
          <leafValues>0.0725582018494606 -0.22103801369667053</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 3 -1.</_>
        <_>1 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 14 -1.</_>
        <_>1 0 1 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 16 -1.</_>
        <_>1 0 1 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 4 3 -1.</_>
        <_>2 0 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 17 -1.</_>
        <_>2 0 2 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 3 2 -1.</_>
        <_>0 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 9 16 -1.</_>
        <_>3 0 3 16 3.</_>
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
        <_>0 0 7 12 -1.</_>
        <_>0 4 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 14 6 -1.</_>
        <_>7 0 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 16 4 -1.</_>
        <_>0 0 8 2 2.</_>
        <_>8 2 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 9 20 -1.</_>
        <_>0 10 9 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 2 -1.</_>
        <_>10 0 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 12 -1.</_>
        <_>0 0 10 6 2.</_>
        <_>10 6 10 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 16 18 -1.</_>
        <_>0 6 16 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 20 -1.</_>
        <_>0 10 20 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 3 2 -1.</_>
        <_>1 1 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 4 12 -1.</_>
        <_>0 5 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 20 2 -1.</_>
        <_>10 1 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 12 -1.</_>
        <_>0 5 10 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 20 19 -1.</_>
        <_>10 1 10 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 15 15 -1.</_>
        <_>0 6 15 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 16 10 -1.</_>
        <_>0 6 16 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 19 12 -1.</_>
        <_>0 7 19 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 1 -1.</_>
        <_>1 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 1 12 -1.</_>
        <_>0 8 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 2 10 -1.</_>
        <_>1 2 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 9 14 -1.</_>
        <_>3 2 3 14 3.</_>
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
        <_>0 2 16 10 -1.</_>
        <_>0 2 8 5 2.</_>
        <_>8 7 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 20 9 -1.</_>
        <_>0 5 20 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 12 -1.</_>
        <_>2 3 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 3 -1.</_>
        <_>3 3 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 10 17 -1.</_>
        <_>5 3 5 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 8 12 -1.</_>
        <_>0 7 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 2 12 -1.</_>
        <_>0 4 1 6 2.</_>
        <_>1 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 4 8 -1.</_>
        <_>0 4 2 4 2.</_>
        <_>2 8 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 4 14 -1.</_>
        <_>2 4 2 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 6 14 -1.</_>
        <_>2 4 2 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 7 16 -1.</_>
        <_>0 12 7 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 1 2 -1.</_>
        <_>0 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 1 10 -1.</_>
        <_>0 10 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 1 15 -1.</_>
        <_>0 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 2 8 -1.</_>
        <_>1 5 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 2 9 -1.</_>
        <_>1 5 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 4 10 -1.</_>
        <_>0 5 2 5 2.</_>
        <_>2 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 4 12 -1.</_>
        <_>0 5 2 6 2.</_>
        <_>2 11 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 6 14 -1.</_>
        <_>0 5 3 7 2.</_>
        <_>3 12 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 8 12 -1.</_>
        <_>4 5 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 18 10 -1.</_>
        <_>6 5 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 18 11 -1.</_>
        <_>6 5 6 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 12 13 -1.</_>
        <_>4 6 4 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 5 14 -1.</_>
        <_>0 13 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 12 4 -1.</_>
        <_>6 6 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 6 14 -1.</_>
        <_>0 13 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 8 14 -1.</_>
        <_>0 13 8 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 16 9 -1.</_>
        <_>8 6 8 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 1 2 -1.</_>
        <_>0 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 9 13 -1.</_>
        <_>3 7 3 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 12 4 -1.</_>
        <_>6 7 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 16 6 -1.</_>
        <_>8 7 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 9 2 -1.</_>
        <_>0 8 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 10 6 -1.</_>
        <_>0 9 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 16 12 -1.</_>
        <_>0 11 16 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 3 -1.</_>
        <_>0 8 18 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 20 10 -1.</_>
        <_>0 12 20 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 10 5 -1.</_>
        <_>5 8 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 12 5 -1.</_>
        <_>6 8 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 14 4 -1.</_>
        <_>7 8 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 14 5 -1.</_>
        <_>7 8 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 16 5 -1.</_>
        <_>8 8 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 20 5 -1.</_>
        <_>10 8 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 10 2 -1.</_>
        <_>0 9 5 1 2.</_>
        <_>5 10 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 6 8 -1.</_>
        <_>0 13 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 16 10 -1.</_>
        <_>0 9 8 5 2.</_>
        <_>8 14 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 20 10 -1.</_>
        <_>0 9 10 5 2.</_>
        <_>10 14 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 14 8 -1.</_>
        <_>0 10 7 4 2.</_>
        <_>7 14 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 16 10 -1.</_>
        <_>0 10 8 5 2.</_>
        <_>8 15 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 15 3 -1.</_>
        <_>0 11 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 6 4 -1.</_>
        <_>3 11 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 20 8 -1.</_>
        <_>0 11 10 4 2.</_>
        <_>10 15 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 16 6 -1.</_>
        <_>0 13 16 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 18 4 -1.</_>
        <_>0 12 9 2 2.</_>
        <_>9 14 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 2 3 -1.</_>
        <_>0 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 15 3 -1.</_>
        <_>0 14 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 3 4 -1.</_>
        <_>0 17 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 12 5 -1.</_>
        <_>6 15 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 1 4 -1.</_>
        <_>0 18 1 2 2.</_>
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
        <_>0 16 4 2 -1.</_>
        <_>0 16 2 1 2.</_>
        <_>2 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 5 2 -1.</_>
        <_>0 17 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 14 2 -1.</_>
        <_>7 16 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 16 4 -1.</_>
        <_>8 16 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 17 2 2 -1.</_>
        <_>0 17 1 1 2.</_>
        <_>1 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 1 2 -1.</_>
        <_>0 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 2 2 -1.</_>
        <_>0 18 1 1 2.</_>
        <_>1 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 2 2 -1.</_>
        <_>0 19 2 1 2.</_>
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
        <_>1 0 1 6 -1.</_>
        <_>1 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 1 18 -1.</_>
        <_>1 6 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 4 2 -1.</_>
        <_>1 0 2 1 2.</_>
        <_>3 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 17 -1.</_>
        <_>5 0 4 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 20 -1.</_>
        <_>5 0 4 20 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 6 20 -1.</_>
        <_>1 10 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 11 15 -1.</_>
        <_>1 5 11 5 3.</_>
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
        <_>1 1 2 2 -1.</_>
        <_>1 2 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 4 2 -1.</_>
        <_>3 1 2 2 2.</_>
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
        <_>1 1 16 19 -1.</_>
        <_>9 1 8 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 19 12 -1.</_>
        <_>1 5 19 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 14 12 -1.</_>
        <_>1 2 7 6 2.</_>
        <_>8 8 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 8 18 -1.</_>
        <_>1 8 8 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 13 18 -1.</_>
        <_>1 8 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 16 8 -1.</_>
        <_>1 6 16 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 2 11 -1.</_>
        <_>2 3 1 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 6 17 -1.</_>
        <_>3 3 2 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 8 2 -1.</_>
        <_>1 3 4 1 2.</_>
        <_>5 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 12 17 -1.</_>
        <_>5 3 4 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 18 2 -1.</_>
        <_>1 3 9 1 2.</_>
        <_>10 4 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 16 3 -1.</_>
        <_>1 4 16 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 19 6 -1.</_>
        <_>1 5 19 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 2 16 -1.</_>
        <_>1 4 1 8 2.</_>
        <_>2 12 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 2 10 -1.</_>
        <_>2 4 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 5 6 -1.</_>
        <_>1 6 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 2 8 -1.</_>
        <_>2 5 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 2 12 -1.</_>
        <_>2 5 1 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 2 15 -1.</_>
        <_>2 5 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 5 6 -1.</_>
        <_>1 7 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 12 3 -1.</_>
        <_>7 5 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 12 5 -1.</_>
        <_>7 5 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 4 6 -1.</_>
        <_>3 6 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 12 2 -1.</_>
        <_>1 6 6 1 2.</_>
        <_>7 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 4 6 -1.</_>
        <_>1 9 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 5 3 -1.</_>
        <_>1 8 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 5 6 -1.</_>
        <_>1 9 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 8 6 -1.</_>
        <_>1 9 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 9 3 -1.</_>
        <_>1 8 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 3 3 -1.</_>
        <_>1 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 9 4 -1.</_>
        <_>4 8 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 18 12 -1.</_>
        <_>1 8 9 6 2.</_>
        <_>10 14 9 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 14 4 -1.</_>
        <_>8 9 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 10 3 -1.</_>
        <_>1 10 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 2 3 -1.</_>
        <_>1 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 2 1 -1.</_>
        <_>2 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 18 2 -1.</_>
        <_>1 13 9 1 2.</_>
        <_>10 14 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 6 6 -1.</_>
        <_>4 14 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 16 16 4 -1.</_>
        <_>1 16 8 2 2.</_>
        <_>9 18 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 14 2 -1.</_>
        <_>1 18 7 1 2.</_>
        <_>8 19 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 18 2 -1.</_>
        <_>1 18 9 1 2.</_>
        <_>10 19 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 6 12 -1.</_>
        <_>4 0 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 7 10 -1.</_>
        <_>2 5 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 2 17 -1.</_>
        <_>3 1 1 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 4 18 -1.</_>
        <_>2 7 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 16 4 -1.</_>
        <_>2 3 16 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 2 12 -1.</_>
        <_>2 8 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 3 12 -1.</_>
        <_>2 6 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 15 8 -1.</_>
        <_>2 6 15 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 4 4 -1.</_>
        <_>4 3 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 3 6 -1.</_>
        <_>2 6 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 10 13 -1.</_>
        <_>7 4 5 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 18 12 -1.</_>
        <_>11 4 9 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 3 3 -1.</_>
        <_>2 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 18 11 -1.</_>
        <_>11 5 9 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 6 -1.</_>
        <_>2 8 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 3 9 -1.</_>
        <_>2 9 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 4 3 -1.</_>
        <_>2 7 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 4 6 -1.</_>
        <_>2 8 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 10 3 -1.</_>
        <_>2 7 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 12 3 -1.</_>
        <_>2 7 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 4 2 -1.</_>
        <_>2 7 2 1 2.</_>
        <_>4 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 4 3 -1.</_>
        <_>2 8 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 8 3 -1.</_>
        <_>6 7 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 6 3 -1.</_>
        <_>2 8 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 8 3 -1.</_>
        <_>2 8 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 10 12 -1.</_>
        <_>2 13 10 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 4 3 -1.</_>
        <_>2 9 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 12 6 -1.</_>
        <_>8 8 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 1 3 -1.</_>
        <_>2 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 1 3 -1.</_>
        <_>2 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 4 8 -1.</_>
        <_>2 10 2 4 2.</_>
        <_>4 14 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 4 3 -1.</_>
        <_>2 11 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 14 10 -1.</_>
        <_>2 10 7 5 2.</_>
        <_>9 15 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 12 15 6 -1.</_>
        <_>2 14 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 13 18 3 -1.</_>
        <_>2 14 18 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 15 10 5 -1.</_>
        <_>7 15 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 2 1 -1.</_>
        <_>3 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 2 4 -1.</_>
        <_>2 16 1 2 2.</_>
        <_>3 18 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 16 10 4 -1.</_>
        <_>2 16 5 2 2.</_>
        <_>7 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 4 2 -1.</_>
        <_>2 17 2 1 2.</_>
        <_>4 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 3 3 -1.</_>
        <_>2 18 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 18 2 1 -1.</_>
        <_>3 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 2 17 -1.</_>
        <_>4 0 1 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 8 -1.</_>
        <_>3 4 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 2 18 -1.</_>
        <_>3 7 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 6 12 -1.</_>
        <_>5 1 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 8 17 -1.</_>
        <_>7 1 4 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 10 10 -1.</_>
        <_>3 6 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 13 10 -1.</_>
        <_>3 6 13 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 5 18 -1.</_>
        <_>3 8 5 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 1 15 -1.</_>
        <_>3 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 2 15 -1.</_>
        <_>3 8 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 4 15 -1.</_>
        <_>3 8 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 10 11 -1.</_>
        <_>8 3 5 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 10 6 -1.</_>
        <_>8 4 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 16 3 -1.</_>
        <_>3 5 16 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 2 3 -1.</_>
        <_>3 6 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 2 15 -1.</_>
        <_>3 10 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 3 9 -1.</_>
        <_>3 8 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 9 -1.</_>
        <_>7 5 4 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 10 -1.</_>
        <_>7 5 4 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 5 6 -1.</_>
        <_>3 7 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 6 10 -1.</_>
        <_>3 10 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 9 -1.</_>
        <_>9 5 6 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 3 -1.</_>
        <_>3 6 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 3 1 -1.</_>
        <_>4 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 1 6 -1.</_>
        <_>3 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 3 6 -1.</_>
        <_>3 8 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 5 3 -1.</_>
        <_>3 7 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 5 8 -1.</_>
        <_>3 10 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 7 3 -1.</_>
        <_>3 7 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 1 3 -1.</_>
        <_>3 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 3 3 -1.</_>
        <_>3 8 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 6 6 -1.</_>
        <_>3 10 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 7 3 -1.</_>
        <_>3 8 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 9 10 -1.</_>
        <_>3 13 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 12 3 -1.</_>
        <_>3 9 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 13 12 -1.</_>
        <_>3 14 13 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 3 3 -1.</_>
        <_>3 10 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 7 3 -1.</_>
        <_>3 10 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 16 3 -1.</_>
        <_>3 10 16 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 4 3 -1.</_>
        <_>3 11 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 9 3 -1.</_>
        <_>3 11 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 10 3 -1.</_>
        <_>3 11 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 12 3 2 -1.</_>
        <_>4 12 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 12 14 8 -1.</_>
        <_>3 12 7 4 2.</_>
        <_>10 16 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 4 4 -1.</_>
        <_>3 14 2 2 2.</_>
        <_>5 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 5 2 -1.</_>
        <_>3 15 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 16 6 -1.</_>
        <_>3 14 8 3 2.</_>
        <_>11 17 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 4 1 -1.</_>
        <_>5 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 15 6 5 -1.</_>
        <_>6 15 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 16 6 4 -1.</_>
        <_>5 16 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 4 1 -1.</_>
        <_>5 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 18 3 2 -1.</_>
        <_>3 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 19 12 1 -1.</_>
        <_>7 19 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 3 2 -1.</_>
        <_>5 0 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 2 18 -1.</_>
        <_>4 6 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 4 15 -1.</_>
        <_>6 0 2 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 12 -1.</_>
        <_>7 0 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 14 4 -1.</_>
        <_>11 0 7 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 7 20 -1.</_>
        <_>4 10 7 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 10 -1.</_>
        <_>4 5 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 14 18 -1.</_>
        <_>4 9 14 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 15 2 -1.</_>
        <_>4 1 15 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 9 11 -1.</_>
        <_>7 1 3 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 4 9 -1.</_>
        <_>4 4 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 2 1 -1.</_>
        <_>5 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 2 3 -1.</_>
        <_>4 3 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 14 12 -1.</_>
        <_>4 2 7 6 2.</_>
        <_>11 8 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 7 2 -1.</_>
        <_>4 4 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 2 12 -1.</_>
        <_>5 4 1 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 6 12 -1.</_>
        <_>6 4 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 9 5 -1.</_>
        <_>7 4 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 3 15 -1.</_>
        <_>4 9 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 9 9 -1.</_>
        <_>7 4 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 14 12 -1.</_>
        <_>11 4 7 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 2 -1.</_>
        <_>5 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 4 10 -1.</_>
        <_>4 5 2 5 2.</_>
        <_>6 10 2 5 2.</_>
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
        <_>4 5 9 4 -1.</_>
        <_>7 5 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 10 4 -1.</_>
        <_>4 5 5 2 2.</_>
        <_>9 7 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 3 3 -1.</_>
        <_>4 7 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 12 9 -1.</_>
        <_>8 6 4 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 5 8 -1.</_>
        <_>4 10 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 10 8 -1.</_>
        <_>9 6 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 12 2 -1.</_>
        <_>4 6 6 1 2.</_>
        <_>10 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 7 3 -1.</_>
        <_>4 7 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 13 6 -1.</_>
        <_>4 8 13 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 2 3 -1.</_>
        <_>4 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 4 8 -1.</_>
        <_>4 7 2 4 2.</_>
        <_>6 11 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 6 6 -1.</_>
        <_>6 7 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 3 3 -1.</_>
        <_>4 8 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 3 10 -1.</_>
        <_>4 12 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 4 8 -1.</_>
        <_>4 11 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 12 12 -1.</_>
        <_>8 7 4 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 10 5 -1.</_>
        <_>9 7 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 12 2 -1.</_>
        <_>4 7 6 1 2.</_>
        <_>10 8 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 14 4 -1.</_>
        <_>4 7 7 2 2.</_>
        <_>11 9 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 14 6 -1.</_>
        <_>11 7 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 3 5 -1.</_>
        <_>5 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 8 12 -1.</_>
        <_>4 8 4 6 2.</_>
        <_>8 14 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 5 3 -1.</_>
        <_>4 9 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 5 8 -1.</_>
        <_>4 12 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 10 5 -1.</_>
        <_>9 8 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 2 2 -1.</_>
        <_>5 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 2 3 -1.</_>
        <_>5 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 3 3 -1.</_>
        <_>4 10 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 6 10 -1.</_>
        <_>4 9 3 5 2.</_>
        <_>7 14 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 14 3 -1.</_>
        <_>11 9 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 2 3 -1.</_>
        <_>4 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 16 4 -1.</_>
        <_>12 10 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 4 8 -1.</_>
        <_>4 12 2 4 2.</_>
        <_>6 16 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 12 10 6 -1.</_>
        <_>4 12 5 3 2.</_>
        <_>9 15 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 4 2 -1.</_>
        <_>4 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 13 3 -1.</_>
        <_>4 14 13 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 15 3 -1.</_>
        <_>4 14 15 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 4 1 -1.</_>
        <_>6 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 12 2 -1.</_>
        <_>4 14 6 1 2.</_>
        <_>10 15 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 7 4 -1.</_>
        <_>4 18 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 12 1 -1.</_>
        <_>10 19 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 2 8 -1.</_>
        <_>6 0 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 4 2 -1.</_>
        <_>7 0 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 20 -1.</_>
        <_>8 0 3 20 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 12 17 -1.</_>
        <_>9 0 4 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 10 12 -1.</_>
        <_>5 0 5 6 2.</_>
        <_>10 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 15 12 -1.</_>
        <_>5 6 15 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 1 18 -1.</_>
        <_>5 7 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 2 2 -1.</_>
        <_>6 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 6 12 -1.</_>
        <_>7 2 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 6 15 -1.</_>
        <_>7 2 2 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 3 18 -1.</_>
        <_>5 8 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 1 2 -1.</_>
        <_>5 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 6 13 -1.</_>
        <_>7 3 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 8 10 -1.</_>
        <_>9 3 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 3 10 -1.</_>
        <_>5 9 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 8 9 -1.</_>
        <_>9 4 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 12 12 -1.</_>
        <_>11 4 6 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 6 3 -1.</_>
        <_>7 5 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 2 8 -1.</_>
        <_>5 9 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 5 10 -1.</_>
        <_>5 10 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 15 2 -1.</_>
        <_>5 6 15 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 6 2 -1.</_>
        <_>5 6 3 1 2.</_>
        <_>8 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 5 3 -1.</_>
        <_>5 7 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 10 2 -1.</_>
        <_>5 6 5 1 2.</_>
        <_>10 7 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 15 10 -1.</_>
        <_>5 11 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 1 8 -1.</_>
        <_>5 11 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 2 6 -1.</_>
        <_>5 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 9 8 -1.</_>
        <_>8 7 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 4 3 -1.</_>
        <_>5 8 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 10 7 -1.</_>
        <_>10 7 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 8 -1.</_>
        <_>5 11 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 7 -1.</_>
        <_>7 8 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 3 3 -1.</_>
        <_>5 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 2 -1.</_>
        <_>5 8 3 1 2.</_>
        <_>8 9 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 3 8 -1.</_>
        <_>5 12 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 12 -1.</_>
        <_>5 8 3 6 2.</_>
        <_>8 14 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 8 5 -1.</_>
        <_>9 8 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 8 12 -1.</_>
        <_>5 8 4 6 2.</_>
        <_>9 14 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 9 3 -1.</_>
        <_>5 9 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 8 6 -1.</_>
        <_>5 12 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 4 -1.</_>
        <_>5 11 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 9 6 -1.</_>
        <_>5 11 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 12 4 -1.</_>
        <_>5 11 12 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 10 8 -1.</_>
        <_>5 14 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 14 9 -1.</_>
        <_>5 13 14 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 15 10 -1.</_>
        <_>5 15 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 15 9 -1.</_>
        <_>5 14 15 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 16 15 2 -1.</_>
        <_>5 17 15 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 4 4 -1.</_>
        <_>6 0 2 2 2.</_>
        <_>8 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 6 1 -1.</_>
        <_>9 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 9 19 -1.</_>
        <_>9 0 3 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 12 9 -1.</_>
        <_>10 0 4 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 10 1 -1.</_>
        <_>11 0 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 12 4 -1.</_>
        <_>6 0 6 2 2.</_>
        <_>12 2 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 12 3 -1.</_>
        <_>12 0 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 12 4 -1.</_>
        <_>12 0 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 1 -1.</_>
        <_>13 0 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 10 10 -1.</_>
        <_>6 5 10 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 2 1 -1.</_>
        <_>7 1 1 1 2.</_>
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
        <_>6 1 6 1 -1.</_>
        <_>8 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 1 9 9 -1.</_>
        <_>6 4 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 16 -1.</_>
        <_>9 2 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 10 8 -1.</_>
        <_>6 6 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 14 6 -1.</_>
        <_>6 4 14 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 1 10 -1.</_>
        <_>6 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 6 1 -1.</_>
        <_>9 3 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 2 10 -1.</_>
        <_>6 9 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 9 15 -1.</_>
        <_>9 4 3 15 3.</_>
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
        <_>6 5 3 11 -1.</_>
        <_>7 5 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 9 10 -1.</_>
        <_>9 5 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 5 6 -1.</_>
        <_>6 8 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 12 8 -1.</_>
        <_>6 5 6 4 2.</_>
        <_>12 9 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 1 8 -1.</_>
        <_>6 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 2 3 -1.</_>
        <_>6 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 4 2 -1.</_>
        <_>6 6 2 1 2.</_>
        <_>8 7 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 4 8 -1.</_>
        <_>8 6 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 6 13 -1.</_>
        <_>9 6 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 8 9 -1.</_>
        <_>10 6 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 10 2 -1.</_>
        <_>6 6 5 1 2.</_>
        <_>11 7 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 10 8 -1.</_>
        <_>11 6 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 14 11 -1.</_>
        <_>13 6 7 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 1 4 -1.</_>
        <_>6 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 7 -1.</_>
        <_>7 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 4 2 -1.</_>
        <_>6 7 2 1 2.</_>
        <_>8 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 3 -1.</_>
        <_>6 8 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 7 -1.</_>
        <_>9 7 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 8 2 -1.</_>
        <_>6 7 4 1 2.</_>
        <_>10 8 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 6 -1.</_>
        <_>6 10 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 7 3 -1.</_>
        <_>6 8 7 1 3.</_>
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
        <_>6 8 2 3 -1.</_>
        <_>6 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 4 5 -1.</_>
        <_>8 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 3 -1.</_>
        <_>6 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 6 -1.</_>
        <_>9 8 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 8 6 -1.</_>
        <_>10 8 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 10 4 -1.</_>
        <_>11 8 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 13 12 -1.</_>
        <_>6 14 13 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 4 2 -1.</_>
        <_>6 9 2 1 2.</_>
        <_>8 10 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 6 2 -1.</_>
        <_>6 9 3 1 2.</_>
        <_>9 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 1 -1.</_>
        <_>7 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 4 6 -1.</_>
        <_>6 10 2 3 2.</_>
        <_>8 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 6 2 -1.</_>
        <_>9 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 9 9 -1.</_>
        <_>6 14 9 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 14 9 -1.</_>
        <_>6 14 14 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 10 6 -1.</_>
        <_>6 15 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 12 3 -1.</_>
        <_>6 13 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 13 6 -1.</_>
        <_>6 14 13 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 2 2 -1.</_>
        <_>6 14 1 1 2.</_>
        <_>7 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 2 4 -1.</_>
        <_>6 16 1 2 2.</_>
        <_>7 18 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 6 4 -1.</_>
        <_>9 16 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 18 14 2 -1.</_>
        <_>6 19 14 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 19 4 1 -1.</_>
        <_>8 19 2 1 2.</_>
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
        <_>7 0 8 4 -1.</_>
        <_>7 0 4 2 2.</_>
        <_>11 2 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 8 10 -1.</_>
        <_>7 0 4 5 2.</_>
        <_>11 5 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 12 14 -1.</_>
        <_>7 0 6 7 2.</_>
        <_>13 7 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 8 4 -1.</_>
        <_>11 1 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 8 8 -1.</_>
        <_>7 5 8 4 2.</_>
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
        <_>7 2 6 13 -1.</_>
        <_>9 2 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 6 17 -1.</_>
        <_>9 2 2 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 9 16 -1.</_>
        <_>10 2 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 9 18 -1.</_>
        <_>10 2 3 18 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 4 1 -1.</_>
        <_>9 3 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 15 -1.</_>
        <_>9 3 2 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 9 10 -1.</_>
        <_>10 3 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 13 15 -1.</_>
        <_>7 8 13 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 13 16 -1.</_>
        <_>7 11 13 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 9 16 -1.</_>
        <_>7 12 9 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 10 3 -1.</_>
        <_>7 5 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 1 15 -1.</_>
        <_>7 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 3 12 -1.</_>
        <_>8 5 1 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 4 5 -1.</_>
        <_>9 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 2 10 -1.</_>
        <_>7 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 7 -1.</_>
        <_>9 6 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 9 11 -1.</_>
        <_>10 6 3 11 3.</_>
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
        <_>7 6 12 14 -1.</_>
        <_>7 6 6 7 2.</_>
        <_>13 13 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 1 3 -1.</_>
        <_>7 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 2 -1.</_>
        <_>7 7 1 1 2.</_>
        <_>8 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 7 -1.</_>
        <_>8 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 3 -1.</_>
        <_>7 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 6 2 -1.</_>
        <_>7 7 3 1 2.</_>
        <_>10 8 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 9 3 -1.</_>
        <_>10 7 3 3 3.</_>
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
        <_>7 8 3 3 -1.</_>
        <_>8 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 2 3 -1.</_>
        <_>7 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 2 -1.</_>
        <_>7 8 2 1 2.</_>
        <_>9 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 3 -1.</_>
        <_>7 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 9 6 -1.</_>
        <_>7 10 9 2 3.</_>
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
        <_>7 9 1 3 -1.</_>
        <_>7 10 1 1 3.</_>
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
        <_>7 9 3 2 -1.</_>
        <_>8 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 2 3 -1.</_>
        <_>8 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 12 1 -1.</_>
        <_>11 9 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 8 -1.</_>
        <_>7 13 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 1 -1.</_>
        <_>8 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 2 2 -1.</_>
        <_>7 10 1 1 2.</_>
        <_>8 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 4 -1.</_>
        <_>8 10 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 4 2 -1.</_>
        <_>7 10 2 1 2.</_>
        <_>9 11 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 3 -1.</_>
        <_>9 10 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 13 8 -1.</_>
        <_>7 14 13 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 1 -1.</_>
        <_>8 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 2 2 -1.</_>
        <_>7 11 1 1 2.</_>
        <_>8 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 2 3 -1.</_>
        <_>7 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 10 6 -1.</_>
        <_>7 14 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 4 2 -1.</_>
        <_>7 12 2 1 2.</_>
        <_>9 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 6 4 -1.</_>
        <_>9 14 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 2 4 -1.</_>
        <_>8 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 4 3 -1.</_>
        <_>9 16 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 3 4 -1.</_>
        <_>7 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 6 4 -1.</_>
        <_>10 16 3 4 2.</_>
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
        <_>7 18 2 1 -1.</_>
        <_>8 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 2 -1.</_>
        <_>9 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 4 -1.</_>
        <_>9 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 4 4 -1.</_>
        <_>8 0 2 2 2.</_>
        <_>10 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 18 -1.</_>
        <_>8 6 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 10 14 -1.</_>
        <_>8 0 5 7 2.</_>
        <_>13 7 5 7 2.</_>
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
        <_>8 1 1 10 -1.</_>
        <_>8 6 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 9 19 -1.</_>
        <_>11 1 3 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 11 -1.</_>
        <_>11 2 3 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 9 13 -1.</_>
        <_>11 2 3 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 12 13 -1.</_>
        <_>14 2 6 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 2 1 -1.</_>
        <_>9 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 6 14 -1.</_>
        <_>10 3 2 14 3.</_>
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
        <_>8 3 7 6 -1.</_>
        <_>8 6 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 10 15 -1.</_>
        <_>8 8 10 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 12 15 -1.</_>
        <_>8 8 12 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 8 3 -1.</_>
        <_>8 5 8 1 3.</_>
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
        <_>8 5 12 14 -1.</_>
        <_>12 5 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 7 3 -1.</_>
        <_>8 6 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 12 4 -1.</_>
        <_>8 7 12 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 12 10 -1.</_>
        <_>8 10 12 5 2.</_>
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
        <_>8 6 4 2 -1.</_>
        <_>8 6 2 1 2.</_>
        <_>10 7 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 6 6 -1.</_>
        <_>10 6 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 3 -1.</_>
        <_>8 7 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 6 2 -1.</_>
        <_>8 6 3 1 2.</_>
        <_>11 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 10 6 -1.</_>
        <_>8 6 5 3 2.</_>
        <_>13 9 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 7 3 -1.</_>
        <_>8 7 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 10 9 -1.</_>
        <_>8 9 10 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 6 -1.</_>
        <_>8 9 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 2 -1.</_>
        <_>8 8 1 1 2.</_>
        <_>9 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 4 -1.</_>
        <_>9 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 4 -1.</_>
        <_>9 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 5 -1.</_>
        <_>9 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 4 2 -1.</_>
        <_>8 8 2 1 2.</_>
        <_>10 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 6 3 -1.</_>
        <_>10 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 6 5 -1.</_>
        <_>10 8 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 9 2 -1.</_>
        <_>11 8 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 6 4 -1.</_>
        <_>8 8 3 2 2.</_>
        <_>11 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 9 8 -1.</_>
        <_>11 8 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 4 4 -1.</_>
        <_>8 10 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 10 4 -1.</_>
        <_>8 8 5 2 2.</_>
        <_>13 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 8 6 -1.</_>
        <_>8 10 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 1 2 -1.</_>
        <_>8 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 1 -1.</_>
        <_>9 9 1 1 3.</_>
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
        <_>8 9 2 2 -1.</_>
        <_>8 9 1 1 2.</_>
        <_>9 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 8 -1.</_>
        <_>8 13 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 10 -1.</_>
        <_>8 14 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 10 4 -1.</_>
        <_>8 9 5 2 2.</_>
        <_>13 11 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 1 3 -1.</_>
        <_>8 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 2 -1.</_>
        <_>8 10 1 1 2.</_>
        <_>9 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 6 -1.</_>
        <_>8 10 1 3 2.</_>
        <_>9 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 6 -1.</_>
        <_>9 10 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 3 -1.</_>
        <_>8 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 4 -1.</_>
        <_>8 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 9 7 -1.</_>
        <_>11 10 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 10 4 -1.</_>
        <_>8 10 5 2 2.</_>
        <_>13 12 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 1 3 -1.</_>
        <_>8 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 2 -1.</_>
        <_>8 11 1 1 2.</_>
        <_>9 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 4 2 -1.</_>
        <_>8 11 2 1 2.</_>
        <_>10 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 10 4 -1.</_>
        <_>8 11 5 2 2.</_>
        <_>13 13 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 7 6 -1.</_>
        <_>8 13 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 10 6 -1.</_>
        <_>8 13 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 12 6 -1.</_>
        <_>8 14 12 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 6 2 -1.</_>
        <_>8 13 3 1 2.</_>
        <_>11 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 9 3 -1.</_>
        <_>8 14 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 10 3 -1.</_>
        <_>8 14 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 11 3 -1.</_>
        <_>8 14 11 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 12 6 -1.</_>
        <_>8 15 12 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 2 1 -1.</_>
        <_>9 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 2 2 -1.</_>
        <_>9 16 1 2 2.</_>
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
        <_>8 17 2 3 -1.</_>
        <_>9 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 11 2 -1.</_>
        <_>8 18 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 4 2 -1.</_>
        <_>8 19 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 3 14 -1.</_>
        <_>9 7 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 11 9 -1.</_>
        <_>9 3 11 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 2 4 -1.</_>
        <_>10 1 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 1 18 -1.</_>
        <_>9 7 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 8 17 -1.</_>
        <_>13 1 4 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 8 18 -1.</_>
        <_>9 7 8 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 11 18 -1.</_>
        <_>9 7 11 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 2 4 -1.</_>
        <_>10 2 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 2 18 -1.</_>
        <_>10 2 1 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 4 15 -1.</_>
        <_>11 2 2 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 1 -1.</_>
        <_>10 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 4 1 -1.</_>
        <_>11 3 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 6 12 -1.</_>
        <_>11 3 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 6 6 -1.</_>
        <_>9 6 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 10 -1.</_>
        <_>10 4 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 11 6 -1.</_>
        <_>9 6 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 4 2 -1.</_>
        <_>9 6 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 7 3 -1.</_>
        <_>9 6 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 1 3 -1.</_>
        <_>9 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 2 -1.</_>
        <_>9 6 1 1 2.</_>
        <_>10 7 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 7 -1.</_>
        <_>10 6 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 3 -1.</_>
        <_>9 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 2 2 -1.</_>
        <_>9 7 1 1 2.</_>
        <_>10 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 2 4 -1.</_>
        <_>10 7 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 6 5 -1.</_>
        <_>11 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 9 8 -1.</_>
        <_>12 7 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 7 6 -1.</_>
        <_>9 9 7 2 3.</_>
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
        <_>9 8 2 3 -1.</_>
        <_>10 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 2 6 -1.</_>
        <_>9 10 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 6 -1.</_>
        <_>9 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 9 3 -1.</_>
        <_>12 8 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 4 -1.</_>
        <_>9 10 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 11 6 -1.</_>
        <_>9 10 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 2 1 -1.</_>
        <_>10 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 1 -1.</_>
        <_>10 9 1 1 3.</_>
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
        <_>9 9 2 2 -1.</_>
        <_>10 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 1 9 -1.</_>
        <_>9 12 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 4 3 -1.</_>
        <_>11 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 9 3 -1.</_>
        <_>12 9 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 5 4 -1.</_>
        <_>9 11 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 8 4 -1.</_>
        <_>9 11 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 3 -1.</_>
        <_>9 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 4 10 -1.</_>
        <_>9 15 4 5 2.</_>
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
        <_>9 11 1 1 2.</_>
        <_>10 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 8 -1.</_>
        <_>9 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 9 1 -1.</_>
        <_>12 11 3 1 3.</_>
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
        <_>9 12 4 2 -1.</_>
        <_>9 12 2 1 2.</_>
        <_>11 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 5 6 -1.</_>
        <_>9 15 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 7 6 -1.</_>
        <_>9 14 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 11 6 -1.</_>
        <_>9 14 11 2 3.</_>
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
        <_>9 14 6 2 -1.</_>
        <_>12 14 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 10 3 -1.</_>
        <_>9 15 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 1 -1.</_>
        <_>11 16 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 6 2 -1.</_>
        <_>12 16 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 17 4 1 -1.</_>
        <_>11 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 1 2 -1.</_>
        <_>10 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 1 14 -1.</_>
        <_>10 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 4 4 -1.</_>
        <_>10 0 2 2 2.</_>
        <_>12 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 8 10 -1.</_>
        <_>10 0 4 5 2.</_>
        <_>14 5 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 4 12 -1.</_>
        <_>10 6 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 10 1 -1.</_>
        <_>15 0 5 1 2.</_>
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
        <_>10 0 10 18 -1.</_>
        <_>15 0 5 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 6 9 -1.</_>
        <_>10 3 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 5 12 -1.</_>
        <_>10 7 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 8 18 -1.</_>
        <_>10 7 8 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 11 -1.</_>
        <_>11 2 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 16 -1.</_>
        <_>11 2 1 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 8 14 -1.</_>
        <_>14 2 4 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 10 6 -1.</_>
        <_>10 4 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 2 8 -1.</_>
        <_>11 3 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 4 1 -1.</_>
        <_>12 3 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 8 15 -1.</_>
        <_>10 8 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 6 -1.</_>
        <_>10 5 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 2 4 -1.</_>
        <_>10 4 1 2 2.</_>
        <_>11 6 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 6 10 -1.</_>
        <_>12 4 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 9 5 -1.</_>
        <_>13 4 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 6 3 -1.</_>
        <_>10 5 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 6 6 -1.</_>
        <_>10 6 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 8 3 -1.</_>
        <_>10 5 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 10 3 -1.</_>
        <_>10 5 10 1 3.</_>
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
        <_>10 5 3 9 -1.</_>
        <_>11 5 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 10 -1.</_>
        <_>11 5 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 2 3 -1.</_>
        <_>10 6 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 6 3 -1.</_>
        <_>12 5 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 8 11 -1.</_>
        <_>14 5 4 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 5 3 -1.</_>
        <_>10 6 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 3 10 -1.</_>
        <_>11 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 9 3 -1.</_>
        <_>13 6 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 8 6 -1.</_>
        <_>10 6 4 3 2.</_>
        <_>14 9 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 6 -1.</_>
        <_>10 9 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 8 6 -1.</_>
        <_>10 9 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 6 5 -1.</_>
        <_>12 8 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 6 6 -1.</_>
        <_>10 8 3 3 2.</_>
        <_>13 11 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 4 4 -1.</_>
        <_>10 10 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 5 4 -1.</_>
        <_>10 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 5 4 -1.</_>
        <_>10 11 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 7 4 -1.</_>
        <_>10 11 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 2 -1.</_>
        <_>10 11 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 6 4 -1.</_>
        <_>10 12 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 10 9 -1.</_>
        <_>10 13 10 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 2 2 -1.</_>
        <_>10 11 1 1 2.</_>
        <_>11 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 8 6 -1.</_>
        <_>10 13 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 9 6 -1.</_>
        <_>10 13 9 2 3.</_>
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
        <_>10 12 3 6 -1.</_>
        <_>10 14 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 5 8 -1.</_>
        <_>10 16 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 9 6 -1.</_>
        <_>10 14 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 2 2 -1.</_>
        <_>10 13 1 1 2.</_>
        <_>11 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 8 3 -1.</_>
        <_>10 14 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 9 6 -1.</_>
        <_>10 15 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 10 6 -1.</_>
        <_>10 15 10 2 3.</_>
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
        <_>10 14 10 6 -1.</_>
        <_>10 16 10 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 6 3 -1.</_>
        <_>12 15 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 16 2 4 -1.</_>
        <_>11 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 2 3 -1.</_>
        <_>11 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 4 3 -1.</_>
        <_>12 17 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 6 2 -1.</_>
        <_>10 18 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 1 2 -1.</_>
        <_>10 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 9 2 -1.</_>
        <_>10 19 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 19 2 1 -1.</_>
        <_>11 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 2 1 -1.</_>
        <_>12 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 4 2 -1.</_>
        <_>13 0 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 5 -1.</_>
        <_>15 0 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 6 10 -1.</_>
        <_>11 1 3 5 2.</_>
        <_>14 6 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 8 1 -1.</_>
        <_>15 1 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 5 18 -1.</_>
        <_>11 7 5 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 2 -1.</_>
        <_>11 2 1 1 2.</_>
        <_>12 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 4 2 -1.</_>
        <_>13 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 8 14 -1.</_>
        <_>11 2 4 7 2.</_>
        <_>15 9 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 8 13 -1.</_>
        <_>15 2 4 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 6 17 -1.</_>
        <_>14 3 3 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 5 6 -1.</_>
        <_>11 5 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 8 15 -1.</_>
        <_>11 8 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 4 3 -1.</_>
        <_>11 5 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 6 3 -1.</_>
        <_>11 5 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 1 3 -1.</_>
        <_>11 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 3 3 -1.</_>
        <_>11 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 5 3 -1.</_>
        <_>11 6 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 2 2 -1.</_>
        <_>11 6 1 1 2.</_>
        <_>12 7 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 1 9 -1.</_>
        <_>11 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 3 8 -1.</_>
        <_>12 6 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 3 3 -1.</_>
        <_>11 7 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 3 8 -1.</_>
        <_>12 7 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 2 2 -1.</_>
        <_>11 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 4 8 -1.</_>
        <_>11 7 2 4 2.</_>
        <_>13 11 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 6 8 -1.</_>
        <_>13 7 2 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 6 6 -1.</_>
        <_>11 7 3 3 2.</_>
        <_>14 10 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 8 6 -1.</_>
        <_>11 9 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 6 5 -1.</_>
        <_>13 8 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 4 -1.</_>
        <_>11 10 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 1 2 -1.</_>
        <_>11 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 6 1 -1.</_>
        <_>14 9 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 3 2 -1.</_>
        <_>11 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 6 3 -1.</_>
        <_>14 9 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 5 2 -1.</_>
        <_>11 10 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 7 3 -1.</_>
        <_>11 10 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 2 6 -1.</_>
        <_>11 10 1 3 2.</_>
        <_>12 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 4 2 -1.</_>
        <_>13 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 5 2 -1.</_>
        <_>11 11 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 2 8 -1.</_>
        <_>12 11 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 2 2 -1.</_>
        <_>11 12 1 1 2.</_>
        <_>12 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 4 8 -1.</_>
        <_>13 12 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 5 3 -1.</_>
        <_>11 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 3 3 -1.</_>
        <_>12 13 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 4 6 -1.</_>
        <_>11 15 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 5 3 -1.</_>
        <_>11 14 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 6 3 -1.</_>
        <_>11 14 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 9 6 -1.</_>
        <_>11 15 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 9 3 -1.</_>
        <_>11 15 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 2 2 -1.</_>
        <_>11 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 2 3 -1.</_>
        <_>13 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 6 2 -1.</_>
        <_>15 0 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 3 9 -1.</_>
        <_>12 3 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 6 14 -1.</_>
        <_>15 0 3 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 8 12 -1.</_>
        <_>12 0 4 6 2.</_>
        <_>16 6 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 3 5 -1.</_>
        <_>13 1 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 2 10 -1.</_>
        <_>12 2 1 5 2.</_>
        <_>13 7 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 2 12 -1.</_>
        <_>12 6 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 2 1 -1.</_>
        <_>13 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 7 2 -1.</_>
        <_>12 4 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 6 4 -1.</_>
        <_>14 4 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 4 8 -1.</_>
        <_>14 4 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 2 3 -1.</_>
        <_>12 6 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 6 1 -1.</_>
        <_>15 5 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 3 3 -1.</_>
        <_>12 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 8 10 -1.</_>
        <_>16 5 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 5 3 -1.</_>
        <_>12 6 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 3 10 -1.</_>
        <_>13 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 2 14 -1.</_>
        <_>13 6 1 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 6 12 -1.</_>
        <_>14 6 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 7 9 -1.</_>
        <_>12 9 7 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 1 9 -1.</_>
        <_>12 10 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 2 6 -1.</_>
        <_>12 9 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 8 12 -1.</_>
        <_>12 11 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 1 2 -1.</_>
        <_>12 9 1 1 2.</_>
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
        <_>12 8 8 1 -1.</_>
        <_>16 8 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 5 4 -1.</_>
        <_>12 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 5 6 -1.</_>
        <_>12 10 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 1 4 -1.</_>
        <_>12 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 6 3 -1.</_>
        <_>15 9 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 4 4 -1.</_>
        <_>12 11 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 8 10 -1.</_>
        <_>12 9 4 5 2.</_>
        <_>16 14 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 6 1 -1.</_>
        <_>15 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 8 1 -1.</_>
        <_>16 10 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 6 3 -1.</_>
        <_>14 12 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 8 2 -1.</_>
        <_>12 12 4 1 2.</_>
        <_>16 13 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 5 3 -1.</_>
        <_>12 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 6 3 -1.</_>
        <_>12 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 1 6 -1.</_>
        <_>12 15 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 3 3 -1.</_>
        <_>12 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 5 3 -1.</_>
        <_>12 14 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 6 6 -1.</_>
        <_>12 15 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 14 7 4 -1.</_>
        <_>12 16 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 16 3 1 -1.</_>
        <_>13 16 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 16 2 2 -1.</_>
        <_>12 16 1 1 2.</_>
        <_>13 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 16 6 2 -1.</_>
        <_>14 16 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 18 4 2 -1.</_>
        <_>14 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 2 1 -1.</_>
        <_>14 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 3 -1.</_>
        <_>16 1 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 3 18 -1.</_>
        <_>13 7 3 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 18 -1.</_>
        <_>13 7 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 2 2 -1.</_>
        <_>13 2 1 1 2.</_>
        <_>14 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 2 8 -1.</_>
        <_>13 2 1 4 2.</_>
        <_>14 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 4 2 -1.</_>
        <_>13 2 2 1 2.</_>
        <_>15 3 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 2 12 -1.</_>
        <_>13 4 1 6 2.</_>
        <_>14 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 4 3 14 -1.</_>
        <_>14 4 1 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 1 3 -1.</_>
        <_>13 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 1 6 -1.</_>
        <_>13 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 2 6 -1.</_>
        <_>13 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 6 2 -1.</_>
        <_>13 6 3 1 2.</_>
        <_>16 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 6 6 -1.</_>
        <_>15 7 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 5 6 -1.</_>
        <_>13 9 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 3 4 -1.</_>
        <_>14 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 6 2 -1.</_>
        <_>16 8 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 4 6 -1.</_>
        <_>13 10 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 6 6 -1.</_>
        <_>13 10 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 3 2 -1.</_>
        <_>13 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 6 3 -1.</_>
        <_>16 9 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 9 5 3 -1.</_>
        <_>13 10 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 6 1 -1.</_>
        <_>16 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 5 2 -1.</_>
        <_>13 12 5 1 2.</_>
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
        <_>13 13 4 2 -1.</_>
        <_>13 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 15 3 4 -1.</_>
        <_>13 17 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 17 4 2 -1.</_>
        <_>13 18 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 2 2 -1.</_>
        <_>14 0 1 1 2.</_>
        <_>15 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 2 2 -1.</_>
        <_>14 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 20 -1.</_>
        <_>17 0 3 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 10 -1.</_>
        <_>14 5 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 4 6 -1.</_>
        <_>14 1 2 3 2.</_>
        <_>16 4 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 1 15 -1.</_>
        <_>14 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 4 2 -1.</_>
        <_>14 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 1 -1.</_>
        <_>17 4 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 4 3 -1.</_>
        <_>14 5 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 1 3 -1.</_>
        <_>14 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 2 3 -1.</_>
        <_>14 6 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 6 9 -1.</_>
        <_>16 5 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 4 9 -1.</_>
        <_>14 8 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 3 9 -1.</_>
        <_>15 6 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 4 2 -1.</_>
        <_>14 6 2 1 2.</_>
        <_>16 7 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 4 9 -1.</_>
        <_>16 6 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 4 -1.</_>
        <_>14 6 3 2 2.</_>
        <_>17 8 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 10 -1.</_>
        <_>14 11 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 3 1 -1.</_>
        <_>15 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 2 2 -1.</_>
        <_>14 7 1 1 2.</_>
        <_>15 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 6 8 -1.</_>
        <_>14 11 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 6 1 -1.</_>
        <_>17 8 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 6 4 -1.</_>
        <_>14 8 3 2 2.</_>
        <_>17 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 10 6 9 -1.</_>
        <_>14 13 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 2 2 -1.</_>
        <_>15 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 6 2 -1.</_>
        <_>14 12 3 1 2.</_>
        <_>17 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 6 6 -1.</_>
        <_>14 14 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 4 4 -1.</_>
        <_>14 13 2 2 2.</_>
        <_>16 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 4 3 -1.</_>
        <_>14 14 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 15 5 2 -1.</_>
        <_>14 16 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 18 6 2 -1.</_>
        <_>14 18 3 1 2.</_>
        <_>17 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 2 1 -1.</_>
        <_>16 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 2 2 -1.</_>
        <_>16 1 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 2 12 -1.</_>
        <_>16 1 1 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 3 2 -1.</_>
        <_>15 2 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 2 1 -1.</_>
        <_>16 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 4 18 -1.</_>
        <_>15 8 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 5 9 -1.</_>
        <_>15 5 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 4 12 -1.</_>
        <_>15 12 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 5 10 -1.</_>
        <_>15 11 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 2 2 -1.</_>
        <_>15 7 1 1 2.</_>
        <_>16 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 1 3 -1.</_>
        <_>15 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 2 2 -1.</_>
        <_>15 9 1 1 2.</_>
        <_>16 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 2 10 -1.</_>
        <_>15 10 1 5 2.</_>
        <_>16 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 3 10 -1.</_>
        <_>16 10 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 4 1 -1.</_>
        <_>17 10 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 1 2 -1.</_>
        <_>15 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 11 2 2 -1.</_>
        <_>15 11 1 1 2.</_>
        <_>16 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 12 4 2 -1.</_>
        <_>15 12 2 1 2.</_>
        <_>17 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 12 3 3 -1.</_>
        <_>15 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 13 2 2 -1.</_>
        <_>15 13 1 1 2.</_>
        <_>16 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 13 3 2 -1.</_>
        <_>16 13 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 15 4 5 -1.</_>
        <_>17 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 17 2 1 -1.</_>
        <_>16 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 17 2 2 -1.</_>
        <_>15 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 20 -1.</_>
        <_>17 0 1 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 4 4 -1.</_>
        <_>16 0 2 2 2.</_>
        <_>18 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 4 18 -1.</_>
        <_>16 7 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 4 16 -1.</_>
        <_>18 3 2 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 3 2 -1.</_>
        <_>16 4 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 3 4 6 -1.</_>
        <_>16 5 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 4 3 6 -1.</_>
        <_>16 6 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 5 2 13 -1.</_>
        <_>17 5 1 13 2.</_>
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
        <_>16 6 2 8 -1.</_>
        <_>17 6 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 4 6 -1.</_>
        <_>16 6 2 3 2.</_>
        <_>18 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 3 3 -1.</_>
        <_>17 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 4 2 -1.</_>
        <_>16 7 2 1 2.</_>
        <_>18 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 4 4 -1.</_>
        <_>16 7 2 2 2.</_>
        <_>18 9 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 4 6 -1.</_>
        <_>16 7 2 3 2.</_>
        <_>18 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 3 7 -1.</_>
        <_>17 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 2 9 -1.</_>
        <_>17 8 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 8 4 6 -1.</_>
        <_>16 8 2 3 2.</_>
        <_>18 11 2 3 2.</_>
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
        <_>16 10 4 6 -1.</_>
        <_>16 10 2 3 2.</_>
        <_>18 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 11 3 4 -1.</_>
        <_>17 11 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 11 4 8 -1.</_>
        <_>16 11 2 4 2.</_>
        <_>18 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 11 4 6 -1.</_>
        <_>16 13 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 15 1 2 -1.</_>
        <_>16 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 17 4 3 -1.</_>
        <_>18 17 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 18 3 2 -1.</_>
        <_>16 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 1 12 -1.</_>
        <_>17 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 1 2 1 -1.</_>
        <_>18 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 1 2 4 -1.</_>
        <_>18 1 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 15 -1.</_>
        <_>18 2 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 6 -1.</_>
        <_>17 4 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 1 2 -1.</_>
        <_>17 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 3 8 -1.</_>
        <_>18 4 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 2 2 -1.</_>
        <_>17 5 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 4 3 12 -1.</_>
        <_>17 10 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 7 2 2 -1.</_>
        <_>17 7 1 1 2.</_>
        <_>18 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 2 -1.</_>
        <_>17 8 1 1 2.</_>
        <_>18 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 3 6 -1.</_>
        <_>18 8 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 3 10 -1.</_>
        <_>17 13 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 13 2 3 -1.</_>
        <_>18 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 19 2 1 -1.</_>
        <_>18 19 1 1 2.</_>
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
        <_>18 0 2 20 -1.</_>
        <_>19 0 1 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 2 2 -1.</_>
        <_>18 2 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 2 12 -1.</_>
        <_>18 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 18 -1.</_>
        <_>18 8 2 6 3.</_>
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
        <_>18 4 1 2 -1.</_>
        <_>18 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 1 2 -1.</_>
        <_>18 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 8 -1.</_>
        <_>18 5 1 4 2.</_>
        <_>19 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 10 -1.</_>
        <_>19 5 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 9 -1.</_>
        <_>18 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 8 -1.</_>
        <_>18 9 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 10 -1.</_>
        <_>18 10 2 5 2.</_>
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
        <_>18 6 2 6 -1.</_>
        <_>18 6 1 3 2.</_>
        <_>19 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 1 10 -1.</_>
        <_>18 11 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 10 -1.</_>
        <_>18 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 7 2 1 -1.</_>
        <_>19 7 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 2 4 -1.</_>
        <_>18 8 1 2 2.</_>
        <_>19 10 1 2 2.</_>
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
        <_>18 9 2 2 -1.</_>
        <_>18 9 1 1 2.</_>
        <_>19 10 1 1 2.</_>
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
        <_>18 10 2 4 -1.</_>
        <_>18 10 1 2 2.</_>
        <_>19 12 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 1 6 -1.</_>
        <_>18 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 4 -1.</_>
        <_>18 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 11 2 1 -1.</_>
        <_>19 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 18 2 2 -1.</_>
        <_>19 18 1 2 2.</_>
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
        <_>19 4 1 6 -1.</_>
        <_>19 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 4 1 12 -1.</_>
        <_>19 8 1 4 3.</_>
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
        <_>19 6 1 8 -1.</_>
        <_>19 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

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
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.3843762874603271</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 63 -0.009095512330532074</internalNodes>
          <leafValues>0.48091602325439453 -0.37737002968788147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.06545308232307434</internalNodes>
          <leafValues>0.4252437353134155 -0.28391358256340027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.002117656171321869</internalNodes>
          <leafValues>0.45349130034446716 -0.2508828341960907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.007626030594110489</internalNodes>
          <leafValues>0.5820592045783997 -0.18513397872447968</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.003099728375673294</internalNodes>
          <leafValues>-0.24036510288715363 0.5924543738365173</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.022050626575946808</internalNodes>
          <leafValues>0.16594508290290833 -0.6834862232208252</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.006476901471614838</internalNodes>
          <leafValues>-0.14972616732120514 0.5556102991104126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.004094196483492851</internalNodes>
          <leafValues>0.5795354843139648 -0.1917048841714859</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.025540605187416077</internalNodes>
          <leafValues>-0.14188633859157562 0.49356594681739807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.0024940622970461845</internalNodes>
          <leafValues>0.5722610950469971 -0.08408196270465851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.003986019641160965</internalNodes>
          <leafValues>-0.16673488914966583 0.5430110692977905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.11365863680839539</internalNodes>
          <leafValues>0.12245531380176544 -0.7308987379074097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.004211008548736572</internalNodes>
          <leafValues>0.3583429157733917 -0.19696734845638275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.03182850778102875</internalNodes>
          <leafValues>-0.7058975100517273 0.09965928643941879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.0004919562488794327</internalNodes>
          <leafValues>0.2515447437763214 -0.21119052171707153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.014569610357284546</internalNodes>
          <leafValues>0.0879962295293808 -0.6666810512542725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.002932371571660042</internalNodes>
          <leafValues>0.38197198510169983 -0.16897886991500854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.01617046445608139</internalNodes>
          <leafValues>-0.8008748888969421 0.07934693992137909</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.095141887664795</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 64 -0.0041723549365997314</internalNodes>
          <leafValues>0.48571428656578064 -0.2803889811038971</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.023553788661956787</internalNodes>
          <leafValues>0.4710884988307953 -0.19521354138851166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.005787001922726631</internalNodes>
          <leafValues>0.531989336013794 -0.2292216271162033</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 0.006470002233982086</internalNodes>
          <leafValues>-0.08248135447502136 0.6248801350593567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.006347227841615677</internalNodes>
          <leafValues>0.46915602684020996 -0.2126256674528122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.0028267093002796173</internalNodes>
          <leafValues>-0.16246157884597778 0.4652579724788666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 0.004762329161167145</internalNodes>
          <leafValues>-0.11523347347974777 0.476542204618454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.005260685458779335</internalNodes>
          <leafValues>0.6108419299125671 -0.1697624772787094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.0017093606293201447</internalNodes>
          <leafValues>0.46164602041244507 -0.11745941638946533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.005367456004023552</internalNodes>
          <leafValues>0.11478053033351898 -0.6225513815879822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.00406145304441452</internalNodes>
          <leafValues>-0.1387062668800354 0.4674340486526489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.001888420432806015</internalNodes>
          <leafValues>0.3301859498023987 -0.18445166945457458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.00244208425283432</internalNodes>
          <leafValues>0.2217642068862915 -0.2960564196109772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.007418528199195862</internalNodes>
          <leafValues>0.13178914785385132 -0.5412596464157104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.027306869626045227</internalNodes>
          <leafValues>-0.6245055198669434 0.098373644053936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.034334927797317505</internalNodes>
          <leafValues>-0.2282683402299881 0.26677462458610535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.031380072236061096</internalNodes>
          <leafValues>-0.7543710470199585 0.08510260283946991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 0.0023315176367759705</internalNodes>
          <leafValues>-0.13692116737365723 0.44035229086875916</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.2353435754776</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 -0.24301421642303467</internalNodes>
          <leafValues>0.46473780274391174 -0.22233502566814423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.009019512683153152</internalNodes>
          <leafValues>0.6354131698608398 -0.1167415976524353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.0044129397720098495</internalNodes>
          <leafValues>-0.2298695296049118 0.6315528750419617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.0022718440741300583</internalNodes>
          <leafValues>-0.11522918194532394 0.5109620094299316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.002029797062277794</internalNodes>
          <leafValues>0.36481836438179016 -0.17278791964054108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.005689121782779694</internalNodes>
          <leafValues>0.20818020403385162 -0.3510097861289978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 0.0023769475519657135</internalNodes>
          <leafValues>-0.10576258599758148 0.5140335559844971</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.001299932599067688</internalNodes>
          <leafValues>-0.1404636800289154 0.3850799798965454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 0.12969428300857544</internalNodes>
          <leafValues>0.10833743959665298 -0.7840040326118469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.0032858550548553467</internalNodes>
          <leafValues>-0.16741366684436798 0.3805212080478668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.01546589657664299</internalNodes>
          <leafValues>-0.6382771134376526 0.08843573182821274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.0012306366115808487</internalNodes>
          <leafValues>0.3478773832321167 -0.17124798893928528</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.0023753494024276733</internalNodes>
          <leafValues>-0.09831885993480682 0.4647388160228729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.011964727193117142</internalNodes>
          <leafValues>-0.4177345633506775 0.12394808232784271</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.009354092180728912</internalNodes>
          <leafValues>0.46787229180336 -0.12077123671770096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.0011368375271558762</internalNodes>
          <leafValues>-0.14939415454864502 0.35032474994659424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.0018158182501792908</internalNodes>
          <leafValues>0.20281174778938293 -0.2476557195186615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 0.0007591070607304573</internalNodes>
          <leafValues>-0.1455373466014862 0.3309938311576843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.02232324331998825</internalNodes>
          <leafValues>0.08278023451566696 -0.5706555247306824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.06550697237253189</internalNodes>
          <leafValues>-0.6750576496124268 0.06556492298841476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.0028388556092977524</internalNodes>
          <leafValues>0.47611477971076965 -0.10347585380077362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.015459954738616943</internalNodes>
          <leafValues>0.11213212460279465 -0.4261319637298584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.0069306157529354095</internalNodes>
          <leafValues>-0.09998837113380432 0.5108294486999512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.002482726238667965</internalNodes>
          <leafValues>-0.6283979415893555 0.09260501712560654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.0013161133974790573</internalNodes>
          <leafValues>-0.13476762175559998 0.35580605268478394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.015169963240623474</internalNodes>
          <leafValues>0.22522014379501343 -0.20972882211208344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.003329206258058548</internalNodes>
          <leafValues>-0.1522110253572464 0.3053564131259918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.016303017735481262</internalNodes>
          <leafValues>0.0891859158873558 -0.5823376178741455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.0012878943234682083</internalNodes>
          <leafValues>0.21360699832439423 -0.20520587265491486</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.1235394477844238</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 231 0.009535711258649826</internalNodes>
          <leafValues>-0.1444685459136963 0.530479907989502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.008175428956747055</internalNodes>
          <leafValues>0.5712073445320129 -0.11413834989070892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.009544737637043</internalNodes>
          <leafValues>0.5281296372413635 -0.19151431322097778</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.006109394133090973</internalNodes>
          <leafValues>-0.18594348430633545 0.4658713936805725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.005756855010986328</internalNodes>
          <leafValues>-0.12422389537096024 0.42057573795318604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.006216868758201599</internalNodes>
          <leafValues>0.1967041790485382 -0.30245640873908997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.017318909987807274</internalNodes>
          <leafValues>-0.6999664306640625 0.06736356019973755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 -0.020040154457092285</internalNodes>
          <leafValues>0.17647014558315277 -0.27059999108314514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.01239311695098877</internalNodes>
          <leafValues>0.0941673144698143 -0.5649014115333557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.003555918112397194</internalNodes>
          <leafValues>0.5070549249649048 -0.10818024724721909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.004538483917713165</internalNodes>
          <leafValues>0.434932142496109 -0.11351224035024643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.0014664512127637863</internalNodes>
          <leafValues>-0.1404244303703308 0.3449183404445648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.004623787477612495</internalNodes>
          <leafValues>0.10065866261720657 -0.5241336822509766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.003219079226255417</internalNodes>
          <leafValues>0.24444392323493958 -0.17821848392486572</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.00496378168463707</internalNodes>
          <leafValues>-0.10821816325187683 0.4264250099658966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.0038723349571228027</internalNodes>
          <leafValues>0.45579105615615845 -0.1198742538690567</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 0.004020992666482925</internalNodes>
          <leafValues>-0.06764760613441467 0.5020131468772888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.004534650593996048</internalNodes>
          <leafValues>-0.678317129611969 0.06203452870249748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.004037776961922646</internalNodes>
          <leafValues>-0.4214307367801666 0.09692377597093582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.004355862736701965</internalNodes>
          <leafValues>-0.13216634094715118 0.3138678967952728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.0008459831587970257</internalNodes>
          <leafValues>0.3867610692977905 -0.10577592998743057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.0032188035547733307</internalNodes>
          <leafValues>-0.10917302966117859 0.3321814239025116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.012224249541759491</internalNodes>
          <leafValues>0.09732895344495773 -0.4617089033126831</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.015569649636745453</internalNodes>
          <leafValues>-0.07184567302465439 0.6758877635002136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.006892208009958267</internalNodes>
          <leafValues>0.09693891555070877 -0.46048933267593384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.007563136518001556</internalNodes>
          <leafValues>-0.13029620051383972 0.3363591730594635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.015128493309020996</internalNodes>
          <leafValues>0.31710299849510193 -0.12373636662960052</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 0.050085484981536865</internalNodes>
          <leafValues>-0.15077698230743408 0.2758903205394745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.1025208830833435</internalNodes>
          <leafValues>0.34287717938423157 -0.11912120133638382</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 -0.001891646534204483</internalNodes>
          <leafValues>-0.3673947751522064 0.11635243147611618</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.0912188291549683</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 14 -0.14578211307525635</internalNodes>
          <leafValues>0.49473685026168823 -0.1853245496749878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 0.00774490088224411</internalNodes>
          <leafValues>-0.12912015616893768 0.4786144196987152</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.005484456196427345</internalNodes>
          <leafValues>0.5605005025863647 -0.1896323263645172</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 -0.0034413300454616547</internalNodes>
          <leafValues>0.5162133574485779 -0.08062459528446198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.0019861506298184395</internalNodes>
          <leafValues>-0.11630256474018097 0.4094341993331909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.002714235335588455</internalNodes>
          <leafValues>-0.12427868694067001 0.34563976526260376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.0031799115240573883</internalNodes>
          <leafValues>0.417892187833786 -0.09892929345369339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.03178904950618744</internalNodes>
          <leafValues>-0.6671419143676758 0.07340248674154282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 -0.007096230983734131</internalNodes>
          <leafValues>0.38554537296295166 -0.10552536696195602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.00855313241481781</internalNodes>
          <leafValues>0.33046382665634155 -0.12623000144958496</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.003860883414745331</internalNodes>
          <leafValues>-0.20828478038311005 0.19489942491054535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.0023284927010536194</internalNodes>
          <leafValues>0.1992412656545639 -0.2567262351512909</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.00578790158033371</internalNodes>
          <leafValues>0.09077141433954239 -0.5200014710426331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.08005307614803314</internalNodes>
          <leafValues>-0.8545675277709961 0.05219438299536705</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.06093466281890869</internalNodes>
          <leafValues>0.03745422139763832 -0.8334912657737732</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.01972047984600067</internalNodes>
          <leafValues>-0.15099655091762543 0.33118391036987305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.002942115068435669</internalNodes>
          <leafValues>0.2782278060913086 -0.13331368565559387</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.0023821303620934486</internalNodes>
          <leafValues>0.3554278612136841 -0.11418566107749939</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.0018154345452785492</internalNodes>
          <leafValues>-0.3649357259273529 0.11539871990680695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.003047330304980278</internalNodes>
          <leafValues>-0.11907148361206055 0.3364054560661316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.010370206087827682</internalNodes>
          <leafValues>0.054012034088373184 -0.8113240599632263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.0677642822265625</internalNodes>
          <leafValues>-0.6007607579231262 0.05221867188811302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.005134372040629387</internalNodes>
          <leafValues>0.38525184988975525 -0.09964475780725479</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.040730610489845276</internalNodes>
          <leafValues>-0.5744339823722839 0.07108400762081146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.0018504485487937927</internalNodes>
          <leafValues>-0.12464499473571777 0.3337585926055908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.005856378003954887</internalNodes>
          <leafValues>-0.08731728047132492 0.46589791774749756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.009102270007133484</internalNodes>
          <leafValues>0.05336561053991318 -0.8080422282218933</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.004365075379610062</internalNodes>
          <leafValues>-0.09673689305782318 0.39998725056648254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.1660635769367218</internalNodes>
          <leafValues>0.3681209087371826 -0.08931761980056763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.002337392419576645</internalNodes>
          <leafValues>-0.1648535132408142 0.20892317593097687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 0.0006804158911108971</internalNodes>
          <leafValues>0.12711139023303986 -0.2621714174747467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.04948437213897705</internalNodes>
          <leafValues>0.04165567085146904 -0.7241264581680298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.0017752349376678467</internalNodes>
          <leafValues>0.2441907674074173 -0.14611411094665527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.014065884053707123</internalNodes>
          <leafValues>0.040696289390325546 -0.8299062848091125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.0033555440604686737</internalNodes>
          <leafValues>-0.14233183860778809 0.269630491733551</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-0.9642146825790405</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 8 -0.6118547916412354</internalNodes>
          <leafValues>0.6145833134651184 -0.1111999973654747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.004069924354553223</internalNodes>
          <leafValues>0.2040054202079773 -0.25766584277153015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.07921648025512695</internalNodes>
          <leafValues>0.08183389902114868 -0.5319422483444214</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 0.01186450943350792</internalNodes>
          <leafValues>-0.07167200744152069 0.5350395441055298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.005277864634990692</internalNodes>
          <leafValues>-0.12463746219873428 0.3670569956302643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.08672291040420532</internalNodes>
          <leafValues>0.326235830783844 -0.15378592908382416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.009599044919013977</internalNodes>
          <leafValues>0.15685680508613586 -0.27691560983657837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.0022513195872306824</internalNodes>
          <leafValues>-0.159149169921875 0.3169734477996826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.004302451387047768</internalNodes>
          <leafValues>0.11223845928907394 -0.4026753604412079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.005375761538743973</internalNodes>
          <leafValues>-0.5945494771003723 0.03522814065217972</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.0009971056133508682</internalNodes>
          <leafValues>0.31201186776161194 -0.12421666830778122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.010203644633293152</internalNodes>
          <leafValues>-0.08140604943037033 0.36757025122642517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 0.011712945997714996</internalNodes>
          <leafValues>0.04392729327082634 -0.6476479172706604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.008735645562410355</internalNodes>
          <leafValues>-0.09300577640533447 0.403054803609848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.005265546962618828</internalNodes>
          <leafValues>0.36979788541793823 -0.08839119225740433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.030320674180984497</internalNodes>
          <leafValues>0.053328871726989746 -0.7083887457847595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.003094550222158432</internalNodes>
          <leafValues>-0.15177097916603088 0.2753838300704956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.09411075711250305</internalNodes>
          <leafValues>-0.6505129933357239 0.0628124549984932</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.008230485022068024</internalNodes>
          <leafValues>-0.7833298444747925 0.03892764076590538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.03799454867839813</internalNodes>
          <leafValues>-0.8582306504249573 0.030007531866431236</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.004166165366768837</internalNodes>
          <leafValues>-0.0883198007941246 0.45339637994766235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.018905330449342728</internalNodes>
          <leafValues>0.03947221487760544 -0.9701546430587769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.0056336671113967896</internalNodes>
          <leafValues>0.3630661368370056 -0.10937997698783875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.02956787496805191</internalNodes>
          <leafValues>0.047916583716869354 -0.8117514848709106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 0.02250772714614868</internalNodes>
          <leafValues>-0.15472307801246643 0.2367461919784546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.029004424810409546</internalNodes>
          <leafValues>0.20197343826293945 -0.16666969656944275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.025957301259040833</internalNodes>
          <leafValues>-0.507514476776123 0.061786532402038574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.0005683461204171181</internalNodes>
          <leafValues>0.29616445302963257 -0.11156663298606873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.000893937423825264</internalNodes>
          <leafValues>0.18279017508029938 -0.17701752483844757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 0.0027180518954992294</internalNodes>
          <leafValues>-0.10070861130952835 0.3478502333164215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.011840011924505234</internalNodes>
          <leafValues>-0.3988460600376129 0.07740384340286255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 0.008395574986934662</internalNodes>
          <leafValues>-0.09777720272541046 0.38305142521858215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.002747347578406334</internalNodes>
          <leafValues>-0.08418302237987518 0.388118714094162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.009352326393127441</internalNodes>
          <leafValues>0.04778679087758064 -0.7484561204910278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.010319169610738754</internalNodes>
          <leafValues>-0.1255633533000946 0.28047752380371094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.00041940249502658844</internalNodes>
          <leafValues>0.12018758803606033 -0.2829810678958893</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.0665563344955444</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 -0.02431490272283554</internalNodes>
          <leafValues>0.35960590839385986 -0.1948331594467163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.008126836270093918</internalNodes>
          <leafValues>0.4902209937572479 -0.11165027320384979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.005188148468732834</internalNodes>
          <leafValues>-0.1787170022726059 0.3927314579486847</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.03195076435804367</internalNodes>
          <leafValues>0.3697771430015564 -0.07730738073587418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 0.005514848977327347</internalNodes>
          <leafValues>-0.13682334125041962 0.3350127339363098</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.01451624184846878</internalNodes>
          <leafValues>0.08411236852407455 -0.47073137760162354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.002901621162891388</internalNodes>
          <leafValues>0.46983006596565247 -0.060578808188438416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.006783239543437958</internalNodes>
          <leafValues>-0.14165106415748596 0.39368048310279846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.05123795568943024</internalNodes>
          <leafValues>-0.09633412957191467 0.3795577585697174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 -0.0235372893512249</internalNodes>
          <leafValues>-0.45844441652297974 0.08066870272159576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.015299852937459946</internalNodes>
          <leafValues>0.053954578936100006 -0.5920036435127258</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.002691628411412239</internalNodes>
          <leafValues>0.092472143471241 -0.3695313334465027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.017665226012468338</internalNodes>
          <leafValues>-0.4744248390197754 0.07250235229730606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.0022928807884454727</internalNodes>
          <leafValues>-0.11584499478340149 0.28841912746429443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.019025474786758423</internalNodes>
          <leafValues>0.047106243669986725 -0.5393894910812378</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.008000418543815613</internalNodes>
          <leafValues>-0.07111965119838715 0.5808370113372803</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.25257349014282227</internalNodes>
          <leafValues>0.5440841317176819 -0.04436721280217171</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.04050423204898834</internalNodes>
          <leafValues>-0.06155684217810631 0.4945392310619354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.020952969789505005</internalNodes>
          <leafValues>0.25099512934684753 -0.17427358031272888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.0014809686690568924</internalNodes>
          <leafValues>-0.1365038901567459 0.24468669295310974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 0.05862462520599365</internalNodes>
          <leafValues>0.05876028910279274 -0.7302972078323364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.003326650708913803</internalNodes>
          <leafValues>0.27906689047813416 -0.13697925209999084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.0005096504464745522</internalNodes>
          <leafValues>0.12435778975486755 -0.2543119192123413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.0026033446192741394</internalNodes>
          <leafValues>0.3155413568019867 -0.10951747745275497</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.001155325211584568</internalNodes>
          <leafValues>-0.319280743598938 0.09679783880710602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.004609368741512299</internalNodes>
          <leafValues>-0.14459748566150665 0.21324996650218964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.07606542855501175</internalNodes>
          <leafValues>-0.8485628962516785 0.029491644352674484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.02639702521264553</internalNodes>
          <leafValues>-0.8025801181793213 0.03409075364470482</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.0009485059417784214</internalNodes>
          <leafValues>-0.10135119408369064 0.30795818567276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.0025761909782886505</internalNodes>
          <leafValues>-0.2646881937980652 0.11289122700691223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 0.001419132575392723</internalNodes>
          <leafValues>0.08895748853683472 -0.36730363965034485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.002658423036336899</internalNodes>
          <leafValues>-0.0904141440987587 0.33760520815849304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.002864137291908264</internalNodes>
          <leafValues>0.38345709443092346 -0.08212394267320633</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.00336611270904541</internalNodes>
          <leafValues>0.16348224878311157 -0.18286718428134918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.05579705536365509</internalNodes>
          <leafValues>0.032322611659765244 -0.7205607295036316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.0015628859400749207</internalNodes>
          <leafValues>-0.11570442467927933 0.24690131843090057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.004180833697319031</internalNodes>
          <leafValues>0.0754987969994545 -0.4225139617919922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.0433223694562912</internalNodes>
          <leafValues>0.04223065450787544 -0.6050171852111816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.014444410800933838</internalNodes>
          <leafValues>-0.11474146693944931 0.2062951773405075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.024033794179558754</internalNodes>
          <leafValues>-0.7150135040283203 0.03904924541711807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.004178415983915329</internalNodes>
          <leafValues>-0.06037290766835213 0.4826374650001526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 0.018546871840953827</internalNodes>
          <leafValues>-0.06621214747428894 0.353403776884079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.003911913372576237</internalNodes>
          <leafValues>0.4050426483154297 -0.06563329696655273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.005514651536941528</internalNodes>
          <leafValues>0.06838314235210419 -0.4139201045036316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.05372188985347748</internalNodes>
          <leafValues>-0.7646266222000122 0.0300606582313776</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-1.110121250152588</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 15 -0.10638377070426941</internalNodes>
          <leafValues>0.5227963328361511 -0.11083540320396423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.0116814523935318</internalNodes>
          <leafValues>0.7365525960922241 -0.062088362872600555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.00746980682015419</internalNodes>
          <leafValues>-0.18107792735099792 0.4689803123474121</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.00835658609867096</internalNodes>
          <leafValues>-0.09725943207740784 0.44150716066360474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.006786804646253586</internalNodes>
          <leafValues>-0.11416011303663254 0.31699612736701965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.04080669581890106</internalNodes>
          <leafValues>0.06737109273672104 -0.5432482957839966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.00380508229136467</internalNodes>
          <leafValues>0.35874104499816895 -0.1261899173259735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.000606282614171505</internalNodes>
          <leafValues>0.1040046364068985 -0.3015839457511902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.0010963291861116886</internalNodes>
          <leafValues>0.34315213561058044 -0.08798309415578842</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 0.009161923080682755</internalNodes>
          <leafValues>-0.08233009278774261 0.3729458451271057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 -0.0005188086070120335</internalNodes>
          <leafValues>-0.3110770285129547 0.13957218825817108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.004121311008930206</internalNodes>
          <leafValues>0.18197928369045258 -0.1933615356683731</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.013359781354665756</internalNodes>
          <leafValues>0.07404226809740067 -0.7862956523895264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.007428310811519623</internalNodes>
          <leafValues>0.31275835633277893 -0.10188881307840347</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.03642234206199646</internalNodes>
          <leafValues>-0.43677693605422974 0.06793291121721268</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.004222899675369263</internalNodes>
          <leafValues>-0.28543993830680847 0.09177939593791962</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.017740897834300995</internalNodes>
          <leafValues>0.034328680485486984 -0.6753789782524109</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 0.0028080586344003677</internalNodes>
          <leafValues>-0.11593258380889893 0.277090460062027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0008858516812324524</internalNodes>
          <leafValues>-0.26498836278915405 0.09932088851928711</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.014786355197429657</internalNodes>
          <leafValues>0.32666799426078796 -0.0797828733921051</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.022677794098854065</internalNodes>
          <leafValues>0.34550681710243225 -0.07946740835905075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.007110947743058205</internalNodes>
          <leafValues>-0.3184739351272583 0.09993818402290344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.013145625591278076</internalNodes>
          <leafValues>0.24763862788677216 -0.10647907853126526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.005709974095225334</internalNodes>
          <leafValues>0.042692892253398895 -0.6101269721984863</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.0034195072948932648</internalNodes>
          <leafValues>0.4040357768535614 -0.07279234379529953</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.0018518604338169098</internalNodes>
          <leafValues>-0.0963108241558075 0.28151819109916687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 -0.0016480721533298492</internalNodes>
          <leafValues>-0.23651057481765747 0.11662370711565018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.009431391954421997</internalNodes>
          <leafValues>0.3122175931930542 -0.08068255335092545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.004424966871738434</internalNodes>
          <leafValues>0.22277653217315674 -0.12294422835111618</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.0010498571209609509</internalNodes>
          <leafValues>0.3407685160636902 -0.08547324687242508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.04058900475502014</internalNodes>
          <leafValues>0.04145830497145653 -0.6609219908714294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 0.00370035320520401</internalNodes>
          <leafValues>0.04866553470492363 -0.4564289450645447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.004605624824762344</internalNodes>
          <leafValues>0.43629997968673706 -0.05615851283073425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.001104552298784256</internalNodes>
          <leafValues>0.09080347418785095 -0.273510605096817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.008476078510284424</internalNodes>
          <leafValues>-0.40290796756744385 0.06167524307966232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.028804585337638855</internalNodes>
          <leafValues>0.062490299344062805 -0.4274370074272156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.005582701414823532</internalNodes>
          <leafValues>0.2659739851951599 -0.10059265792369843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.008882790803909302</internalNodes>
          <leafValues>0.3665767014026642 -0.06557589024305344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.04067835211753845</internalNodes>
          <leafValues>0.20174643397331238 -0.1248466745018959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.0837838351726532</internalNodes>
          <leafValues>-0.1331878900527954 0.2015327662229538</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.0051606185734272</internalNodes>
          <leafValues>-0.08472391963005066 0.3178974688053131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.05260203778743744</internalNodes>
          <leafValues>0.2397710531949997 -0.11301583051681519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.01999478228390217</internalNodes>
          <leafValues>-0.574927031993866 0.057777039706707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.005590666085481644</internalNodes>
          <leafValues>0.04570058733224869 -0.560786783695221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.000764157623052597</internalNodes>
          <leafValues>-0.14119595289230347 0.19481515884399414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.003868548199534416</internalNodes>
          <leafValues>-0.08785262703895569 0.3052677810192108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.001978843007236719</internalNodes>
          <leafValues>0.5268346071243286 -0.05185255408287048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.0007343702018260956</internalNodes>
          <leafValues>0.12228809297084808 -0.2072051614522934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.0014194454997777939</internalNodes>
          <leafValues>-0.10942523926496506 0.2550913989543915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.009617719799280167</internalNodes>
          <leafValues>0.06872688233852386 -0.3987642228603363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.0004083537496626377</internalNodes>
          <leafValues>-0.2594977915287018 0.10453889518976212</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.0011130766943097115</internalNodes>
          <leafValues>0.3544957637786865 -0.07738061249256134</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.045748740434646606</internalNodes>
          <leafValues>-0.43185344338417053 0.06261894851922989</leafValues>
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
        <_>0 0 6 2 -1.</_>
        <_>2 0 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 20 -1.</_>
        <_>6 0 6 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 7 6 -1.</_>
        <_>0 3 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 12 6 -1.</_>
        <_>0 2 12 2 3.</_>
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
        <_>0 1 8 16 -1.</_>
        <_>0 1 4 8 2.</_>
        <_>4 9 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 10 10 -1.</_>
        <_>5 1 5 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 18 19 -1.</_>
        <_>6 1 6 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 2 2 -1.</_>
        <_>1 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 16 14 -1.</_>
        <_>0 13 16 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 13 14 6 -1.</_>
        <_>0 16 14 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 20 4 -1.</_>
        <_>0 18 20 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 11 2 -1.</_>
        <_>1 2 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 8 17 -1.</_>
        <_>5 3 4 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 15 4 -1.</_>
        <_>6 8 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 6 5 -1.</_>
        <_>4 11 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 10 6 -1.</_>
        <_>6 12 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 6 3 -1.</_>
        <_>3 13 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 8 4 -1.</_>
        <_>5 13 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 6 10 -1.</_>
        <_>2 5 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 4 6 -1.</_>
        <_>2 7 2 3 2.</_>
        <_>4 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 2 2 -1.</_>
        <_>4 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 8 12 -1.</_>
        <_>7 1 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 9 2 -1.</_>
        <_>6 4 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 2 6 -1.</_>
        <_>3 5 1 3 2.</_>
        <_>4 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 15 6 -1.</_>
        <_>3 7 15 2 3.</_>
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
        <_>3 6 2 8 -1.</_>
        <_>3 6 1 4 2.</_>
        <_>4 10 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 13 14 -1.</_>
        <_>3 13 13 7 2.</_>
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
        <_>3 12 16 6 -1.</_>
        <_>3 14 16 2 3.</_>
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
        <_>4 0 3 4 -1.</_>
        <_>4 2 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 14 11 -1.</_>
        <_>11 0 7 11 2.</_>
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
        <_>4 1 9 12 -1.</_>
        <_>7 1 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 9 3 -1.</_>
        <_>7 3 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 9 9 -1.</_>
        <_>4 6 9 3 3.</_>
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
        <_>4 6 2 2 -1.</_>
        <_>4 6 1 1 2.</_>
        <_>5 7 1 1 2.</_>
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
        <_>4 7 3 1 -1.</_>
        <_>5 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 2 6 -1.</_>
        <_>4 7 1 3 2.</_>
        <_>5 10 1 3 2.</_>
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
        <_>4 8 7 3 -1.</_>
        <_>4 9 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 2 2 -1.</_>
        <_>4 11 1 1 2.</_>
        <_>5 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 3 6 -1.</_>
        <_>5 3 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 3 -1.</_>
        <_>8 0 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 5 -1.</_>
        <_>8 0 3 5 3.</_>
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
        <_>5 3 6 4 -1.</_>
        <_>5 3 3 2 2.</_>
        <_>8 5 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 3 2 -1.</_>
        <_>6 5 1 2 3.</_>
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
        <_>5 6 2 4 -1.</_>
        <_>5 6 1 2 2.</_>
        <_>6 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 6 9 -1.</_>
        <_>7 6 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 2 8 -1.</_>
        <_>5 7 1 4 2.</_>
        <_>6 11 1 4 2.</_>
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
        <_>5 9 2 2 -1.</_>
        <_>5 9 1 1 2.</_>
        <_>6 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 9 6 -1.</_>
        <_>8 12 3 6 3.</_>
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
        <_>6 0 6 6 -1.</_>
        <_>6 2 6 2 3.</_>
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
        <_>6 0 8 2 -1.</_>
        <_>6 1 8 1 2.</_>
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
        <_>6 2 9 2 -1.</_>
        <_>9 2 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 3 1 -1.</_>
        <_>7 3 1 1 3.</_>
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
        <_>6 3 3 3 -1.</_>
        <_>7 3 1 3 3.</_>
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
        <_>6 4 9 2 -1.</_>
        <_>9 4 3 2 3.</_>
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
        <_>6 5 6 10 -1.</_>
        <_>8 5 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 8 3 -1.</_>
        <_>6 6 8 1 3.</_>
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
        <_>6 8 2 2 -1.</_>
        <_>6 8 1 1 2.</_>
        <_>7 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 8 -1.</_>
        <_>7 10 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 5 3 -1.</_>
        <_>6 14 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 2 10 -1.</_>
        <_>7 0 1 5 2.</_>
        <_>8 5 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 4 12 -1.</_>
        <_>7 4 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 12 10 -1.</_>
        <_>13 0 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 11 2 -1.</_>
        <_>7 1 11 1 2.</_>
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
        <_>7 2 3 3 -1.</_>
        <_>8 2 1 3 3.</_>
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
        <_>7 2 9 4 -1.</_>
        <_>10 2 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 7 6 -1.</_>
        <_>7 4 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 2 2 -1.</_>
        <_>8 3 1 2 2.</_>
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
        <_>7 3 3 5 -1.</_>
        <_>8 3 1 5 3.</_>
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
        <_>7 4 3 3 -1.</_>
        <_>8 4 1 3 3.</_>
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
        <_>7 4 12 8 -1.</_>
        <_>13 4 6 8 2.</_>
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
        <_>7 5 3 2 -1.</_>
        <_>8 5 1 2 3.</_>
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
        <_>7 5 3 4 -1.</_>
        <_>8 5 1 4 3.</_>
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
        <_>7 6 3 1 -1.</_>
        <_>8 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 5 -1.</_>
        <_>9 6 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 5 6 -1.</_>
        <_>7 9 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 7 -1.</_>
        <_>9 9 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 12 6 -1.</_>
        <_>7 14 12 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 3 4 -1.</_>
        <_>8 12 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 3 8 -1.</_>
        <_>8 12 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 9 6 -1.</_>
        <_>7 15 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 10 6 -1.</_>
        <_>7 14 5 3 2.</_>
        <_>12 17 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 17 5 2 -1.</_>
        <_>7 18 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 19 6 1 -1.</_>
        <_>10 19 3 1 2.</_>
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
        <_>8 2 3 1 -1.</_>
        <_>9 2 1 1 3.</_>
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
        <_>8 2 3 4 -1.</_>
        <_>9 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 6 -1.</_>
        <_>9 2 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 4 16 -1.</_>
        <_>8 2 2 8 2.</_>
        <_>10 10 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 9 -1.</_>
        <_>8 5 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 10 6 -1.</_>
        <_>13 2 5 6 2.</_>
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
        <_>8 3 3 3 -1.</_>
        <_>9 3 1 3 3.</_>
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
        <_>8 4 6 4 -1.</_>
        <_>8 4 3 2 2.</_>
        <_>11 6 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 5 -1.</_>
        <_>10 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 11 -1.</_>
        <_>10 5 2 11 2.</_>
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
        <_>8 6 4 4 -1.</_>
        <_>10 6 2 4 2.</_>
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
        <_>8 7 6 6 -1.</_>
        <_>10 7 2 6 3.</_>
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
        <_>8 9 2 6 -1.</_>
        <_>9 9 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 4 -1.</_>
        <_>8 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 5 6 -1.</_>
        <_>8 12 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 9 -1.</_>
        <_>9 10 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 4 8 -1.</_>
        <_>10 10 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 12 10 -1.</_>
        <_>14 10 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 6 -1.</_>
        <_>9 11 1 6 2.</_>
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
        <_>8 12 3 2 -1.</_>
        <_>9 12 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 10 1 -1.</_>
        <_>13 12 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 12 8 -1.</_>
        <_>14 12 6 8 2.</_>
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
        <_>8 14 3 4 -1.</_>
        <_>9 14 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 7 2 -1.</_>
        <_>8 18 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 5 2 -1.</_>
        <_>8 19 5 1 2.</_>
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
        <_>9 0 9 4 -1.</_>
        <_>9 2 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 3 -1.</_>
        <_>10 1 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 3 6 -1.</_>
        <_>9 3 3 2 3.</_>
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
        <_>9 2 4 6 -1.</_>
        <_>9 4 4 2 3.</_>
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
        <_>9 3 3 4 -1.</_>
        <_>10 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 10 -1.</_>
        <_>9 8 3 5 2.</_>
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
        <_>9 4 3 3 -1.</_>
        <_>10 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 10 14 -1.</_>
        <_>14 4 5 14 2.</_>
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
        <_>9 6 3 2 -1.</_>
        <_>10 6 1 2 3.</_>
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
        <_>9 7 2 12 -1.</_>
        <_>9 13 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 3 12 -1.</_>
        <_>9 11 3 4 3.</_>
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
        <_>9 8 2 8 -1.</_>
        <_>9 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 10 -1.</_>
        <_>9 13 3 5 2.</_>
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
        <_>9 9 2 10 -1.</_>
        <_>9 14 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 6 -1.</_>
        <_>10 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 7 -1.</_>
        <_>10 10 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 3 2 -1.</_>
        <_>9 11 3 1 2.</_>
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
        <_>9 12 1 6 -1.</_>
        <_>9 15 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 3 6 -1.</_>
        <_>10 12 1 6 3.</_>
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
        <_>9 16 2 4 -1.</_>
        <_>9 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 4 -1.</_>
        <_>9 16 2 2 2.</_>
        <_>11 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 1 2 -1.</_>
        <_>9 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 6 -1.</_>
        <_>10 0 1 3 2.</_>
        <_>11 3 1 3 2.</_>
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
        <_>10 1 10 18 -1.</_>
        <_>15 1 5 18 2.</_>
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
        <_>10 5 3 1 -1.</_>
        <_>11 5 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 3 -1.</_>
        <_>11 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 3 5 -1.</_>
        <_>11 5 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 1 12 -1.</_>
        <_>10 12 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 2 12 -1.</_>
        <_>11 7 1 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 1 10 -1.</_>
        <_>10 14 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 6 -1.</_>
        <_>10 14 1 3 2.</_>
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
        <_>10 16 4 2 -1.</_>
        <_>10 16 2 1 2.</_>
        <_>12 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 7 4 -1.</_>
        <_>11 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 5 9 -1.</_>
        <_>11 4 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 2 -1.</_>
        <_>12 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 4 -1.</_>
        <_>11 2 1 2 2.</_>
        <_>12 4 1 2 2.</_>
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
        <_>11 2 8 9 -1.</_>
        <_>15 2 4 9 2.</_>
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
        <_>11 3 3 3 -1.</_>
        <_>12 3 1 3 3.</_>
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
        <_>11 7 3 2 -1.</_>
        <_>12 7 1 2 3.</_>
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
        <_>11 14 3 4 -1.</_>
        <_>12 14 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 4 4 -1.</_>
        <_>13 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 6 4 -1.</_>
        <_>14 15 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 2 4 -1.</_>
        <_>12 1 1 2 2.</_>
        <_>13 3 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 8 1 -1.</_>
        <_>16 7 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 2 4 -1.</_>
        <_>12 8 1 2 2.</_>
        <_>13 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 4 2 -1.</_>
        <_>12 11 2 1 2.</_>
        <_>14 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 4 4 -1.</_>
        <_>12 13 2 2 2.</_>
        <_>14 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 4 6 -1.</_>
        <_>12 16 4 3 2.</_>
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
        <_>13 4 2 4 -1.</_>
        <_>13 4 1 2 2.</_>
        <_>14 6 1 2 2.</_>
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
        <_>13 7 2 4 -1.</_>
        <_>13 7 1 2 2.</_>
        <_>14 9 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 3 2 -1.</_>
        <_>14 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 2 4 -1.</_>
        <_>13 8 1 2 2.</_>
        <_>14 10 1 2 2.</_>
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
        <_>13 9 2 6 -1.</_>
        <_>13 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 10 2 4 -1.</_>
        <_>13 10 1 2 2.</_>
        <_>14 12 1 2 2.</_>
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
        <_>13 10 4 6 -1.</_>
        <_>13 10 2 3 2.</_>
        <_>15 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 2 4 -1.</_>
        <_>13 12 1 2 2.</_>
        <_>14 14 1 2 2.</_>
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
        <_>14 5 2 8 -1.</_>
        <_>14 5 1 4 2.</_>
        <_>15 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 2 4 -1.</_>
        <_>14 8 1 2 2.</_>
        <_>15 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 1 6 -1.</_>
        <_>14 12 1 3 2.</_>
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
        <_>14 10 2 4 -1.</_>
        <_>14 10 1 2 2.</_>
        <_>15 12 1 2 2.</_>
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
        <_>14 11 6 2 -1.</_>
        <_>17 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 6 3 -1.</_>
        <_>16 13 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 18 3 2 -1.</_>
        <_>14 19 3 1 2.</_>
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
        <_>15 0 5 20 -1.</_>
        <_>15 10 5 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 12 3 5 -1.</_>
        <_>18 12 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 8 -1.</_>
        <_>19 0 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 1 2 4 -1.</_>
        <_>18 3 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 2 -1.</_>
        <_>19 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 10 2 2 -1.</_>
        <_>19 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 6 1 4 -1.</_>
        <_>19 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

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
      <stageThreshold>-1.5175927877426147</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 67 -0.054614126682281494</internalNodes>
          <leafValues>0.5289891958236694 -0.7121710777282715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.11923953890800476</internalNodes>
          <leafValues>0.6083983778953552 -0.4332176446914673</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.15583086013793945</internalNodes>
          <leafValues>-0.2940390110015869 0.7136729955673218</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.004690971225500107</internalNodes>
          <leafValues>0.37209436297416687 -0.4389292895793915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 0.019990235567092896</internalNodes>
          <leafValues>-0.18892228603363037 0.6580426692962646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.012966260313987732</internalNodes>
          <leafValues>0.6619213819503784 -0.1529168337583542</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 0.00021477928385138512</internalNodes>
          <leafValues>-0.33901268243789673 0.318573921918869</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.237247347831726</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 201 0.06954073905944824</internalNodes>
          <leafValues>-0.42020323872566223 0.5817694664001465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.009450018405914307</internalNodes>
          <leafValues>0.3265441656112671 -0.45030322670936584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.06320634484291077</internalNodes>
          <leafValues>0.43128877878189087 -0.38796621561050415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.00405479222536087</internalNodes>
          <leafValues>0.4872508943080902 -0.2391131967306137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.009962759912014008</internalNodes>
          <leafValues>-0.1818518340587616 0.5607638955116272</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.011419802904129028</internalNodes>
          <leafValues>0.235047847032547 -0.5770243406295776</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.011524595320224762</internalNodes>
          <leafValues>0.5178844928741455 -0.1882496327161789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.00678664818406105</internalNodes>
          <leafValues>-0.1605481207370758 0.4516538977622986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.005104050040245056</internalNodes>
          <leafValues>0.491474986076355 -0.10427641868591309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.057749003171920776</internalNodes>
          <leafValues>0.04916118457913399 -0.8461588025093079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.004654869437217712</internalNodes>
          <leafValues>0.1874258667230606 -0.35786351561546326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.0030353106558322906</internalNodes>
          <leafValues>0.4417777955532074 -0.14889512956142426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.1197873204946518</internalNodes>
          <leafValues>-0.8002443313598633 0.07879537343978882</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-0.9998655915260315</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 64 -0.05341567099094391</internalNodes>
          <leafValues>0.5600000023841858 -0.3256198465824127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 -0.031762585043907166</internalNodes>
          <leafValues>0.47611817717552185 -0.2954998314380646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 0.11080268025398254</internalNodes>
          <leafValues>-0.22279880940914154 0.5437896251678467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.01638251543045044</internalNodes>
          <leafValues>0.23556570708751678 -0.4379625618457794</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.002349644899368286</internalNodes>
          <leafValues>-0.23548682034015656 0.2705606520175934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 0.001352757215499878</internalNodes>
          <leafValues>0.17315058410167694 -0.3769664168357849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.004423443228006363</internalNodes>
          <leafValues>-0.18384112417697906 0.4581237733364105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.00682482123374939</internalNodes>
          <leafValues>0.42229127883911133 -0.11736034601926804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.005543515086174011</internalNodes>
          <leafValues>0.5771491527557373 -0.11462290585041046</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.0972079336643219</internalNodes>
          <leafValues>-0.7578458786010742 0.09075729548931122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.0044459812343120575</internalNodes>
          <leafValues>0.3392132818698883 -0.1691119223833084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.014644354581832886</internalNodes>
          <leafValues>-0.2217857539653778 0.23927746713161469</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 0.004581250250339508</internalNodes>
          <leafValues>-0.14227449893951416 0.3873455226421356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.1501719355583191</internalNodes>
          <leafValues>0.2791808843612671 -0.19751125574111938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 0.040754497051239014</internalNodes>
          <leafValues>-0.1204185038805008 0.513739824295044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 -0.01696649193763733</internalNodes>
          <leafValues>0.24067747592926025 -0.24057140946388245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.13469113409519196</internalNodes>
          <leafValues>-0.7299621105194092 0.06282038241624832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.17784801125526428</internalNodes>
          <leafValues>-0.4592597186565399 0.10825709998607635</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.2049882411956787</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 26 -0.2090950310230255</internalNodes>
          <leafValues>0.4131661355495453 -0.31464967131614685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.0044281966984272</internalNodes>
          <leafValues>0.29438650608062744 -0.3047162592411041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.022130027413368225</internalNodes>
          <leafValues>0.291309654712677 -0.2987576127052307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 0.0364936888217926</internalNodes>
          <leafValues>-0.14969083666801453 0.42932307720184326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0008561927825212479</internalNodes>
          <leafValues>-0.27088311314582825 0.2714330852031708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.059358835220336914</internalNodes>
          <leafValues>0.3149253726005554 -0.17827221751213074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.005564156919717789</internalNodes>
          <leafValues>-0.13406051695346832 0.5533312559127808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.02957284450531006</internalNodes>
          <leafValues>0.14394773542881012 -0.3885308504104614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.01509229838848114</internalNodes>
          <leafValues>-0.07204318791627884 0.7210650444030762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 -0.012043938040733337</internalNodes>
          <leafValues>0.2803530693054199 -0.2011677324771881</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.004080463200807571</internalNodes>
          <leafValues>0.36635100841522217 -0.14042599499225616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.004482947289943695</internalNodes>
          <leafValues>-0.17058181762695312 0.31547918915748596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.0049230121076107025</internalNodes>
          <leafValues>-0.08075755089521408 0.41794970631599426</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 -0.035724490880966187</internalNodes>
          <leafValues>-0.6044734716415405 0.08019305020570755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.17682132124900818</internalNodes>
          <leafValues>-0.6224155426025391 0.07634970545768738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.0011516809463500977</internalNodes>
          <leafValues>0.12428031116724014 -0.3811139464378357</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.0017541386187076569</internalNodes>
          <leafValues>0.32260599732398987 -0.1850338876247406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 0.003268107771873474</internalNodes>
          <leafValues>-0.10185039788484573 0.4373917877674103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.21590861678123474</internalNodes>
          <leafValues>-0.6556886434555054 0.07420364022254944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.024581819772720337</internalNodes>
          <leafValues>0.18966341018676758 -0.22344046831130981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.06936948001384735</internalNodes>
          <leafValues>-0.5772135853767395 0.0725972056388855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.029019534587860107</internalNodes>
          <leafValues>-0.05007530003786087 0.863745391368866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.05211073160171509</internalNodes>
          <leafValues>-0.06717515736818314 0.5005112886428833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.021939605474472046</internalNodes>
          <leafValues>0.17675329744815826 -0.22628182172775269</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.014658667147159576</internalNodes>
          <leafValues>0.2756425738334656 -0.13452820479869843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.0010174605995416641</internalNodes>
          <leafValues>0.22166334092617035 -0.15839852392673492</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 -0.09590062499046326</internalNodes>
          <leafValues>-0.6109544634819031 0.07391274720430374</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.0014430806040763855</internalNodes>
          <leafValues>0.13769450783729553 -0.3243412375450134</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.0891298055648804</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 27 -0.4472543001174927</internalNodes>
          <leafValues>0.566724419593811 -0.243162602186203</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.00620429590344429</internalNodes>
          <leafValues>0.3583033084869385 -0.15396642684936523</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0009081009775400162</internalNodes>
          <leafValues>0.18284165859222412 -0.30622634291648865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.006198160350322723</internalNodes>
          <leafValues>-0.12683427333831787 0.6624943017959595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.04555729031562805</internalNodes>
          <leafValues>0.2738102972507477 -0.2149113565683365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.027479439973831177</internalNodes>
          <leafValues>0.09291114658117294 -0.41403666138648987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.40285277366638184</internalNodes>
          <leafValues>-0.7008553743362427 0.09366448223590851</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.013601530343294144</internalNodes>
          <leafValues>0.7274765968322754 -0.08005382120609283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -0.0028446391224861145</internalNodes>
          <leafValues>0.3309774398803711 -0.13141441345214844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.05455809831619263</internalNodes>
          <leafValues>-0.12612663209438324 0.3738880455493927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.0011868961155414581</internalNodes>
          <leafValues>-0.1447649598121643 0.41077110171318054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.01371748000383377</internalNodes>
          <leafValues>0.47120922803878784 -0.099846251308918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.14593613147735596</internalNodes>
          <leafValues>0.24831047654151917 -0.21576017141342163</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 0.12950736284255981</internalNodes>
          <leafValues>0.03159327432513237 -0.8696032166481018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.08820158243179321</internalNodes>
          <leafValues>-0.5610315203666687 0.06170186772942543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.06804916262626648</internalNodes>
          <leafValues>-0.745853066444397 0.04684467241168022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 0.0008688131347298622</internalNodes>
          <leafValues>-0.17215222120285034 0.26130151748657227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.040488943457603455</internalNodes>
          <leafValues>0.07397505640983582 -0.6163886785507202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.00400986522436142</internalNodes>
          <leafValues>-0.13320858776569366 0.30877014994621277</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.1140928715467453</internalNodes>
          <leafValues>-0.5799212455749512 0.07018893212080002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.010987797752022743</internalNodes>
          <leafValues>-0.07209885120391846 0.6880321502685547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.0012611355632543564</internalNodes>
          <leafValues>0.29168450832366943 -0.11171183735132217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.00889328122138977</internalNodes>
          <leafValues>0.11433574557304382 -0.2634694576263428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 0.0008518295362591743</internalNodes>
          <leafValues>0.1014377698302269 -0.34946322441101074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.0025356020778417587</internalNodes>
          <leafValues>-0.4467447102069855 0.08109574764966965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.03487277030944824</internalNodes>
          <leafValues>-0.15205791592597961 0.23447966575622559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.009336009621620178</internalNodes>
          <leafValues>-0.09657252579927444 0.5099710822105408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.18582159280776978</internalNodes>
          <leafValues>-0.6324272155761719 0.07712123543024063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.004036561585962772</internalNodes>
          <leafValues>0.4743509888648987 -0.07876156270503998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0029109641909599304</internalNodes>
          <leafValues>0.17114737629890442 -0.22722166776657104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 5.0459057092666626e-05</internalNodes>
          <leafValues>-0.2543164789676666 0.13742482662200928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.012138971127569675</internalNodes>
          <leafValues>0.790457010269165 -0.043136682361364365</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.1615269184112549</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 14 -0.19272086024284363</internalNodes>
          <leafValues>0.4217854142189026 -0.1800411492586136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.20436570048332214</internalNodes>
          <leafValues>0.32737937569618225 -0.21326163411140442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.002818189561367035</internalNodes>
          <leafValues>0.17557522654533386 -0.3486408591270447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.03241923451423645</internalNodes>
          <leafValues>0.2618378698825836 -0.19041413068771362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.0043229833245277405</internalNodes>
          <leafValues>-0.236250638961792 0.1877269148826599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.007601264864206314</internalNodes>
          <leafValues>-0.053766313940286636 0.6944617629051208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.21226468682289124</internalNodes>
          <leafValues>0.06620880961418152 -0.7417380213737488</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.0014019813388586044</internalNodes>
          <leafValues>0.19180680811405182 -0.22608715295791626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 -0.06806911528110504</internalNodes>
          <leafValues>-0.8340633511543274 0.026613160967826843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.0006778780370950699</internalNodes>
          <leafValues>-0.26726531982421875 0.1301407814025879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.3388407826423645</internalNodes>
          <leafValues>0.03162259981036186 -0.886474072933197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.0025423849001526833</internalNodes>
          <leafValues>0.41675007343292236 -0.10744500905275345</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.039076097309589386</internalNodes>
          <leafValues>0.08457813411951065 -0.5048583149909973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.006499655544757843</internalNodes>
          <leafValues>-0.1235053688287735 0.2798599600791931</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.053424105048179626</internalNodes>
          <leafValues>-0.5279986262321472 0.07766085863113403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 0.0014579938724637032</internalNodes>
          <leafValues>-0.08987326174974442 0.4732205271720886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.019929423928260803</internalNodes>
          <leafValues>0.16335119307041168 -0.1867038905620575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.0016016727313399315</internalNodes>
          <leafValues>0.34905511140823364 -0.09529057890176773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 -0.2453988790512085</internalNodes>
          <leafValues>-0.4643741846084595 0.07489648461341858</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 3.969529643654823e-05</internalNodes>
          <leafValues>-0.17664143443107605 0.19166649878025055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.0007513426244258881</internalNodes>
          <leafValues>0.09763205796480179 -0.31464287638664246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.05068178102374077</internalNodes>
          <leafValues>-0.6053038239479065 0.05328332260251045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.0021362416446208954</internalNodes>
          <leafValues>-0.11062142997980118 0.33586230874061584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 -0.016546521335840225</internalNodes>
          <leafValues>0.5392868518829346 -0.052931588143110275</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0012646885588765144</internalNodes>
          <leafValues>-0.3620862662792206 0.08181232213973999</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.04765036702156067</internalNodes>
          <leafValues>-0.503207266330719 0.05314400792121887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.0008823517709970474</internalNodes>
          <leafValues>0.11599099636077881 -0.26967060565948486</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 5.0708651542663574e-05</internalNodes>
          <leafValues>-0.1420973688364029 0.22874216735363007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.0007251403294503689</internalNodes>
          <leafValues>-0.09434611350297928 0.3446682095527649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.038042619824409485</internalNodes>
          <leafValues>-0.40594837069511414 0.07969126105308533</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.004756301641464233</internalNodes>
          <leafValues>-0.2247024029493332 0.12534864246845245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.02718862146139145</internalNodes>
          <leafValues>-0.760057806968689 0.03776683658361435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.03382107615470886</internalNodes>
          <leafValues>0.18858864903450012 -0.2021380513906479</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.0027991365641355515</internalNodes>
          <leafValues>0.32463860511779785 -0.10989174246788025</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.10327368974685669</internalNodes>
          <leafValues>-0.048818133771419525 0.6153849959373474</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.006964974105358124</internalNodes>
          <leafValues>0.0651550441980362 -0.5430536866188049</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.017732493579387665</internalNodes>
          <leafValues>0.3934156000614166 -0.08047206699848175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.041564762592315674</internalNodes>
          <leafValues>0.08144589513540268 -0.39719638228416443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 -0.004504039883613586</internalNodes>
          <leafValues>0.20839253067970276 -0.14579622447490692</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.042457520961761475</internalNodes>
          <leafValues>0.14048577845096588 -0.20343084633350372</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.17139390110969543</internalNodes>
          <leafValues>-0.600273072719574 0.057699136435985565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.014967255294322968</internalNodes>
          <leafValues>0.30958446860313416 -0.10915366560220718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.011630550026893616</internalNodes>
          <leafValues>0.08527481555938721 -0.32384392619132996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 0.002942260354757309</internalNodes>
          <leafValues>-0.0835772156715393 0.40427643060684204</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.003757171332836151</internalNodes>
          <leafValues>-0.4337524473667145 0.07075583189725876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.05205947160720825</internalNodes>
          <leafValues>-0.10260935127735138 0.2972489297389984</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.0247294902801514</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 32 -0.06966494023799896</internalNodes>
          <leafValues>0.33415842056274414 -0.24209167063236237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.045712679624557495</internalNodes>
          <leafValues>0.25766274333000183 -0.267427921295166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.00408974289894104</internalNodes>
          <leafValues>-0.2820071876049042 0.1887022703886032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.017813846468925476</internalNodes>
          <leafValues>0.14223244786262512 -0.39802756905555725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 0.12263193726539612</internalNodes>
          <leafValues>-0.18483413755893707 0.22503802180290222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.002419993281364441</internalNodes>
          <leafValues>0.3951728641986847 -0.1465165764093399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 0.01900342106819153</internalNodes>
          <leafValues>-0.011412426829338074 0.6411834359169006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.022305913269519806</internalNodes>
          <leafValues>-0.06198875978589058 0.4487222731113434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.025620847940444946</internalNodes>
          <leafValues>0.2204301506280899 -0.15629176795482635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.0030773133039474487</internalNodes>
          <leafValues>0.12434356659650803 -0.24684056639671326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.003920812159776688</internalNodes>
          <leafValues>0.29102927446365356 -0.1377735584974289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.02759857103228569</internalNodes>
          <leafValues>0.5844884514808655 -0.05838743969798088</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.0013049934059381485</internalNodes>
          <leafValues>0.2927386164665222 -0.09943628311157227</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.007361024618148804</internalNodes>
          <leafValues>0.14513511955738068 -0.22895877063274384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.0036440864205360413</internalNodes>
          <leafValues>-0.23928655683994293 0.1370387226343155</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.010233640670776367</internalNodes>
          <leafValues>0.3838910162448883 -0.08733316510915756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.00974699854850769</internalNodes>
          <leafValues>-0.11168844252824783 0.2762826681137085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 -0.0014091487973928452</internalNodes>
          <leafValues>-0.33696460723876953 0.09301815927028656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.0031231045722961426</internalNodes>
          <leafValues>0.07373767346143723 -0.3647143840789795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.007097152993083</internalNodes>
          <leafValues>0.5052962899208069 -0.05809449777007103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.001565396785736084</internalNodes>
          <leafValues>-0.17749983072280884 0.23498749732971191</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.0012379549443721771</internalNodes>
          <leafValues>0.11739738285541534 -0.2519315779209137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.1945704221725464</internalNodes>
          <leafValues>-0.03485311567783356 0.6170229911804199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.019900456070899963</internalNodes>
          <leafValues>0.19455109536647797 -0.1503765881061554</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.012739516794681549</internalNodes>
          <leafValues>0.3662678599357605 -0.08235038071870804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.07681213319301605</internalNodes>
          <leafValues>-0.4375151991844177 0.06982327252626419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 0.0013766326010227203</internalNodes>
          <leafValues>0.10678808391094208 -0.24785219132900238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.0377022922039032</internalNodes>
          <leafValues>0.39309263229370117 -0.09385892003774643</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 -0.012700200080871582</internalNodes>
          <leafValues>0.14352717995643616 -0.20578451454639435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.01626320742070675</internalNodes>
          <leafValues>0.5757219195365906 -0.04744128882884979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 0.013428717851638794</internalNodes>
          <leafValues>0.07728199660778046 -0.3908366560935974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 -0.002830732613801956</internalNodes>
          <leafValues>0.17681600153446198 -0.18330612778663635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.023271240293979645</internalNodes>
          <leafValues>-0.042829982936382294 0.5939382910728455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 0.00032709166407585144</internalNodes>
          <leafValues>-0.18976634740829468 0.15791253745555878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.13033853471279144</internalNodes>
          <leafValues>-0.5316984057426453 0.06389196962118149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.675829291343689</internalNodes>
          <leafValues>0.4176500141620636 -0.06564038246870041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 -0.02192145586013794</internalNodes>
          <leafValues>0.3834369480609894 -0.07310254871845245</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 0.002399580553174019</internalNodes>
          <leafValues>0.06350285559892654 -0.475612610578537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.002185128629207611</internalNodes>
          <leafValues>-0.12003025412559509 0.20285268127918243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.0013773851096630096</internalNodes>
          <leafValues>0.32343679666519165 -0.0741957500576973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.026013651862740517</internalNodes>
          <leafValues>-0.6138268709182739 0.04940054565668106</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 0.0029562264680862427</internalNodes>
          <leafValues>0.06498805433511734 -0.3704497218132019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 0.0010398272424936295</internalNodes>
          <leafValues>-0.13306279480457306 0.24850890040397644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.002179112285375595</internalNodes>
          <leafValues>0.07570502907037735 -0.37177711725234985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 -0.0034979432821273804</internalNodes>
          <leafValues>0.11359220743179321 -0.23333199322223663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 0.00417030043900013</internalNodes>
          <leafValues>-0.047403786331415176 0.5753575563430786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.0005997447296977043</internalNodes>
          <leafValues>0.2203831523656845 -0.11086320877075195</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.0102874040603638</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 33 -0.08489668369293213</internalNodes>
          <leafValues>0.2826712727546692 -0.228291317820549</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.027439773082733154</internalNodes>
          <leafValues>-0.17334675788879395 0.29560595750808716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.00041712820529937744</internalNodes>
          <leafValues>-0.2351519614458084 0.15952563285827637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.004342418164014816</internalNodes>
          <leafValues>0.309174507856369 -0.1216573491692543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.024440377950668335</internalNodes>
          <leafValues>0.18572700023651123 -0.18401972949504852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.008218124508857727</internalNodes>
          <leafValues>0.3291620910167694 -0.09465629607439041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.01303042471408844</internalNodes>
          <leafValues>0.33405405282974243 -0.09875822067260742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.12685377895832062</internalNodes>
          <leafValues>-0.7197151780128479 0.06489687412977219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.0010621510446071625</internalNodes>
          <leafValues>-0.27354493737220764 0.10863270610570908</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.05848909914493561</internalNodes>
          <leafValues>-0.638788640499115 0.06323374062776566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.004416201263666153</internalNodes>
          <leafValues>0.4657200574874878 -0.08686766773462296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.003111794590950012</internalNodes>
          <leafValues>0.0763552114367485 -0.44873616099357605</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.007345080375671387</internalNodes>
          <leafValues>0.08149485290050507 -0.3638544976711273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.26987913250923157</internalNodes>
          <leafValues>-0.7821992039680481 0.035870522260665894</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.07922248542308807</internalNodes>
          <leafValues>0.044158171862363815 -0.542031466960907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.009665746241807938</internalNodes>
          <leafValues>-0.3288068473339081 0.07503529638051987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.0013219919055700302</internalNodes>
          <leafValues>-0.11935532093048096 0.21888130903244019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.004556827247142792</internalNodes>
          <leafValues>0.29718485474586487 -0.09128614515066147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.0007329699583351612</internalNodes>
          <leafValues>-0.29568204283714294 0.09081435203552246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 -0.09685993194580078</internalNodes>
          <leafValues>-0.4135071933269501 0.05492093414068222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 0.0004118774086236954</internalNodes>
          <leafValues>0.08205510675907135 -0.32812076807022095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.0027033276855945587</internalNodes>
          <leafValues>-0.1002662181854248 0.26403263211250305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.0015226919203996658</internalNodes>
          <leafValues>-0.24986913800239563 0.10559477657079697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.005800221115350723</internalNodes>
          <leafValues>-0.06985199451446533 0.45290541648864746</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.2297428399324417</internalNodes>
          <leafValues>-0.6115275025367737 0.04783109948039055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.002317490056157112</internalNodes>
          <leafValues>0.0630546286702156 -0.4267476499080658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.005356975831091404</internalNodes>
          <leafValues>-0.5216630697250366 0.04883387312293053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 -0.02324627712368965</internalNodes>
          <leafValues>0.4866943061351776 -0.05740136653184891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.015563413500785828</internalNodes>
          <leafValues>0.06358606368303299 -0.4091913402080536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.001093503087759018</internalNodes>
          <leafValues>-0.13351808488368988 0.22386771440505981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.03592480719089508</internalNodes>
          <leafValues>0.06367317587137222 -0.4339672327041626</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.0006935447454452515</internalNodes>
          <leafValues>0.11475250124931335 -0.21853803098201752</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.016265645623207092</internalNodes>
          <leafValues>-0.2763989269733429 0.10952983796596527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.002147449180483818</internalNodes>
          <leafValues>-0.37622925639152527 0.07163134962320328</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.48605048656463623</internalNodes>
          <leafValues>-0.7611423134803772 0.033147625625133514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.10562823712825775</internalNodes>
          <leafValues>-0.42474034428596497 0.05016428604722023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0015680082142353058</internalNodes>
          <leafValues>0.23706403374671936 -0.11733593046665192</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.06431862711906433</internalNodes>
          <leafValues>0.030792154371738434 -0.706201434135437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.02296871691942215</internalNodes>
          <leafValues>-0.04073921963572502 0.6847007274627686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.03717046231031418</internalNodes>
          <leafValues>-0.5864395499229431 0.04798463359475136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.10900798439979553</internalNodes>
          <leafValues>0.1776190549135208 -0.12573128938674927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.04705530405044556</internalNodes>
          <leafValues>-0.06069207936525345 0.41935187578201294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.007039368152618408</internalNodes>
          <leafValues>0.18573342263698578 -0.1623653918504715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.023902669548988342</internalNodes>
          <leafValues>0.12134768068790436 -0.19022728502750397</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.000998801551759243</internalNodes>
          <leafValues>0.23175594210624695 -0.1245766282081604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.004905499517917633</internalNodes>
          <leafValues>0.10579293966293335 -0.2766621708869934</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.08043678104877472</internalNodes>
          <leafValues>-0.5507956743240356 0.04267982393503189</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.0005888864398002625</internalNodes>
          <leafValues>-0.11035440862178802 0.23371197283267975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.0010521532967686653</internalNodes>
          <leafValues>0.07418037205934525 -0.32901522517204285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 -0.23945634067058563</internalNodes>
          <leafValues>-0.5105781555175781 0.040195032954216</leafValues>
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
        <_>0 0 2 3 -1.</_>
        <_>1 0 1 3 2.</_>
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
        <_>0 0 10 17 -1.</_>
        <_>5 0 5 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 1 12 -1.</_>
        <_>0 7 1 6 2.</_>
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
        <_>0 3 2 3 -1.</_>
        <_>1 3 1 3 2.</_>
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
        <_>0 3 3 2 -1.</_>
        <_>0 4 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 8 9 -1.</_>
        <_>4 3 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 10 7 -1.</_>
        <_>5 3 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 12 3 -1.</_>
        <_>6 3 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 11 16 -1.</_>
        <_>0 11 11 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 2 3 -1.</_>
        <_>1 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 8 15 -1.</_>
        <_>4 4 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 18 1 -1.</_>
        <_>6 4 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 12 2 -1.</_>
        <_>0 9 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 2 3 -1.</_>
        <_>1 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 8 6 -1.</_>
        <_>4 11 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 8 8 -1.</_>
        <_>4 12 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 2 -1.</_>
        <_>1 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 12 14 -1.</_>
        <_>5 0 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 6 13 -1.</_>
        <_>4 1 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 12 17 -1.</_>
        <_>7 1 6 17 2.</_>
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
        <_>1 2 3 16 -1.</_>
        <_>2 2 1 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 18 10 -1.</_>
        <_>7 2 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 18 18 -1.</_>
        <_>7 2 6 18 3.</_>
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
        <_>1 3 18 16 -1.</_>
        <_>1 3 9 8 2.</_>
        <_>10 11 9 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 15 6 -1.</_>
        <_>1 5 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 3 13 -1.</_>
        <_>2 4 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 6 11 -1.</_>
        <_>4 4 3 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 12 12 -1.</_>
        <_>5 4 4 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 16 4 -1.</_>
        <_>1 6 16 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 19 15 -1.</_>
        <_>1 9 19 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 18 10 -1.</_>
        <_>1 5 9 5 2.</_>
        <_>10 10 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 3 4 -1.</_>
        <_>2 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 8 12 -1.</_>
        <_>6 0 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 15 4 -1.</_>
        <_>2 2 15 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 17 18 -1.</_>
        <_>2 6 17 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 18 8 -1.</_>
        <_>2 4 18 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 13 -1.</_>
        <_>5 1 3 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 16 16 -1.</_>
        <_>2 1 8 8 2.</_>
        <_>10 9 8 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 4 11 -1.</_>
        <_>4 3 2 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 17 16 -1.</_>
        <_>2 12 17 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 14 15 -1.</_>
        <_>2 10 14 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 12 9 -1.</_>
        <_>6 6 4 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 7 2 -1.</_>
        <_>2 7 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 16 9 -1.</_>
        <_>2 10 16 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 17 9 -1.</_>
        <_>2 10 17 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 3 7 -1.</_>
        <_>3 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 3 5 -1.</_>
        <_>3 9 1 5 3.</_>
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
        <_>3 0 7 6 -1.</_>
        <_>3 3 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 11 15 -1.</_>
        <_>3 5 11 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 12 18 -1.</_>
        <_>3 6 12 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 13 2 -1.</_>
        <_>3 1 13 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 12 -1.</_>
        <_>7 5 4 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 4 10 -1.</_>
        <_>3 11 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 14 6 -1.</_>
        <_>10 9 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 10 4 10 -1.</_>
        <_>3 10 2 5 2.</_>
        <_>5 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 9 16 -1.</_>
        <_>7 0 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 12 10 -1.</_>
        <_>8 0 4 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 11 6 -1.</_>
        <_>4 3 11 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 12 2 -1.</_>
        <_>4 1 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 2 18 -1.</_>
        <_>4 10 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 11 18 -1.</_>
        <_>4 7 11 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 16 4 -1.</_>
        <_>4 7 16 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 2 2 -1.</_>
        <_>4 7 1 1 2.</_>
        <_>5 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 10 7 -1.</_>
        <_>9 9 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 9 2 -1.</_>
        <_>7 11 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 8 6 -1.</_>
        <_>8 11 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 9 6 -1.</_>
        <_>4 15 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 6 2 -1.</_>
        <_>4 17 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 10 2 -1.</_>
        <_>5 0 5 1 2.</_>
        <_>10 1 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 5 8 -1.</_>
        <_>5 4 5 4 2.</_>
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
        <_>5 0 11 6 -1.</_>
        <_>5 3 11 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 2 8 -1.</_>
        <_>5 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 9 12 -1.</_>
        <_>8 1 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 9 14 -1.</_>
        <_>8 2 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 10 16 -1.</_>
        <_>5 3 5 8 2.</_>
        <_>10 11 5 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 6 6 -1.</_>
        <_>5 6 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 6 16 -1.</_>
        <_>5 4 3 8 2.</_>
        <_>8 12 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 4 7 -1.</_>
        <_>7 5 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 9 3 -1.</_>
        <_>8 5 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 15 13 -1.</_>
        <_>10 5 5 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 12 6 -1.</_>
        <_>9 7 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 7 2 -1.</_>
        <_>5 8 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 3 6 -1.</_>
        <_>5 10 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 9 8 -1.</_>
        <_>8 8 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 10 6 -1.</_>
        <_>10 10 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 4 3 -1.</_>
        <_>7 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 6 2 -1.</_>
        <_>5 11 3 1 2.</_>
        <_>8 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 6 2 -1.</_>
        <_>5 12 3 1 2.</_>
        <_>8 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 9 3 -1.</_>
        <_>5 15 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 4 17 -1.</_>
        <_>8 0 2 17 2.</_>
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
        <_>6 1 6 18 -1.</_>
        <_>6 7 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 6 16 -1.</_>
        <_>6 2 3 8 2.</_>
        <_>9 10 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 8 6 -1.</_>
        <_>6 4 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 9 8 -1.</_>
        <_>9 3 3 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 5 6 -1.</_>
        <_>6 6 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 7 6 -1.</_>
        <_>6 6 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 9 10 -1.</_>
        <_>9 6 3 10 3.</_>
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
        <_>6 8 5 2 -1.</_>
        <_>6 9 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 2 6 -1.</_>
        <_>6 11 2 2 3.</_>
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
        <_>6 10 4 8 -1.</_>
        <_>8 10 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 8 6 -1.</_>
        <_>6 14 8 2 3.</_>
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
        <_>7 0 6 20 -1.</_>
        <_>7 0 3 10 2.</_>
        <_>10 10 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 12 11 -1.</_>
        <_>11 0 4 11 3.</_>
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
        <_>7 1 7 2 -1.</_>
        <_>7 2 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 11 2 -1.</_>
        <_>7 2 11 1 2.</_>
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
        <_>7 3 6 15 -1.</_>
        <_>10 3 3 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 5 15 -1.</_>
        <_>7 8 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 7 15 -1.</_>
        <_>7 8 7 5 3.</_>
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
        <_>7 4 6 11 -1.</_>
        <_>10 4 3 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 7 6 -1.</_>
        <_>7 8 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 13 15 -1.</_>
        <_>7 10 13 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 5 4 -1.</_>
        <_>7 8 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 7 4 -1.</_>
        <_>7 8 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 4 -1.</_>
        <_>7 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 8 9 -1.</_>
        <_>11 8 4 9 2.</_>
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
        <_>7 9 6 4 -1.</_>
        <_>7 9 3 2 2.</_>
        <_>10 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 2 4 -1.</_>
        <_>7 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 6 2 -1.</_>
        <_>7 10 3 1 2.</_>
        <_>10 11 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 2 6 -1.</_>
        <_>8 12 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 4 6 -1.</_>
        <_>7 14 4 2 3.</_>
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
        <_>7 16 3 1 -1.</_>
        <_>8 16 1 1 3.</_>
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
        <_>8 0 3 6 -1.</_>
        <_>9 0 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 10 -1.</_>
        <_>8 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 6 17 -1.</_>
        <_>11 0 3 17 2.</_>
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
        <_>8 0 5 15 -1.</_>
        <_>8 5 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 1 3 -1.</_>
        <_>8 2 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 2 2 -1.</_>
        <_>8 1 1 1 2.</_>
        <_>9 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 2 3 -1.</_>
        <_>8 2 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 4 18 -1.</_>
        <_>8 7 4 6 3.</_>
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
        <_>8 2 7 14 -1.</_>
        <_>8 9 7 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 3 6 -1.</_>
        <_>9 3 1 6 3.</_>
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
        <_>8 6 3 4 -1.</_>
        <_>9 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 9 12 -1.</_>
        <_>8 12 9 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 4 -1.</_>
        <_>8 10 2 2 2.</_>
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
        <_>8 8 6 2 -1.</_>
        <_>8 9 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 2 -1.</_>
        <_>8 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 6 -1.</_>
        <_>8 11 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 6 -1.</_>
        <_>8 12 2 2 3.</_>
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
        <_>8 11 3 9 -1.</_>
        <_>9 11 1 9 3.</_>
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
        <_>9 0 10 4 -1.</_>
        <_>9 2 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 1 3 -1.</_>
        <_>9 2 1 1 3.</_>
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
        <_>9 2 3 1 -1.</_>
        <_>10 2 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 2 18 -1.</_>
        <_>9 8 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 3 4 -1.</_>
        <_>9 7 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 3 14 -1.</_>
        <_>9 12 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 8 12 -1.</_>
        <_>9 11 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 2 9 -1.</_>
        <_>9 9 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 6 -1.</_>
        <_>9 8 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 9 12 -1.</_>
        <_>9 12 9 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 1 9 -1.</_>
        <_>9 10 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 4 4 -1.</_>
        <_>9 9 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 1 6 -1.</_>
        <_>9 10 1 2 3.</_>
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
        <_>9 10 3 2 -1.</_>
        <_>9 11 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 3 6 -1.</_>
        <_>9 12 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 6 -1.</_>
        <_>9 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 2 -1.</_>
        <_>9 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 4 -1.</_>
        <_>9 14 2 2 2.</_>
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
        <_>9 16 1 3 -1.</_>
        <_>9 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 3 -1.</_>
        <_>10 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 2 -1.</_>
        <_>10 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 4 6 -1.</_>
        <_>10 4 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 5 4 -1.</_>
        <_>10 8 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 7 4 -1.</_>
        <_>10 9 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 2 2 -1.</_>
        <_>10 10 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 4 -1.</_>
        <_>10 10 2 2 2.</_>
        <_>12 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 4 5 -1.</_>
        <_>12 10 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 9 5 -1.</_>
        <_>13 14 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 1 3 -1.</_>
        <_>11 1 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 4 1 -1.</_>
        <_>13 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 2 6 -1.</_>
        <_>11 7 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 17 9 2 -1.</_>
        <_>14 17 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 11 -1.</_>
        <_>16 2 4 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 16 -1.</_>
        <_>16 2 4 16 2.</_>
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
        <_>12 6 8 3 -1.</_>
        <_>16 6 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 4 8 -1.</_>
        <_>12 12 2 4 2.</_>
        <_>14 16 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 1 8 -1.</_>
        <_>13 4 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 6 1 -1.</_>
        <_>15 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 4 14 -1.</_>
        <_>15 0 2 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 16 -1.</_>
        <_>16 1 3 16 2.</_>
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
        <_>13 8 6 5 -1.</_>
        <_>15 8 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 6 3 -1.</_>
        <_>15 12 2 3 3.</_>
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
        <_>13 12 6 1 -1.</_>
        <_>16 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 4 6 16 -1.</_>
        <_>16 4 2 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 7 6 10 -1.</_>
        <_>16 7 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 6 4 -1.</_>
        <_>17 8 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 9 6 6 -1.</_>
        <_>17 9 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 2 4 -1.</_>
        <_>14 11 1 2 2.</_>
        <_>15 13 1 2 2.</_>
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
        <_>14 12 4 6 -1.</_>
        <_>14 12 2 3 2.</_>
        <_>16 15 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 12 4 2 -1.</_>
        <_>14 13 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 3 3 9 -1.</_>
        <_>16 3 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 4 2 6 -1.</_>
        <_>15 4 1 3 2.</_>
        <_>16 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 5 1 14 -1.</_>
        <_>15 12 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 3 7 -1.</_>
        <_>16 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 4 6 -1.</_>
        <_>17 7 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 8 3 3 -1.</_>
        <_>16 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 9 3 4 -1.</_>
        <_>16 9 1 4 3.</_>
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
        <_>15 12 2 6 -1.</_>
        <_>15 12 1 3 2.</_>
        <_>16 15 1 3 2.</_>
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
        <_>16 8 2 4 -1.</_>
        <_>17 8 1 4 2.</_>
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
        <_>18 16 2 4 -1.</_>
        <_>19 16 1 4 2.</_>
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
        <_>19 0 1 12 -1.</_>
        <_>19 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 18 1 2 -1.</_>
        <_>19 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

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
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.313520073890686</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 44 -0.12440158426761627</internalNodes>
          <leafValues>0.834319531917572 -0.3169174790382385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.009915649890899658</internalNodes>
          <leafValues>0.3796808123588562 -0.45354384183883667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.0018640737980604172</internalNodes>
          <leafValues>0.5424802899360657 -0.18728262186050415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.004448249936103821</internalNodes>
          <leafValues>0.6440672278404236 -0.1592591404914856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.0036719292402267456</internalNodes>
          <leafValues>-0.21836967766284943 0.6137701272964478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.002995874732732773</internalNodes>
          <leafValues>-0.15893542766571045 0.5302575826644897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.1015494167804718</internalNodes>
          <leafValues>-0.1298377811908722 0.5114418268203735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.001113666221499443</internalNodes>
          <leafValues>-0.14723849296569824 0.5440976619720459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.003716900944709778</internalNodes>
          <leafValues>-0.13065916299819946 0.491475373506546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 0.0010180454701185226</internalNodes>
          <leafValues>-0.17539450526237488 0.3865930140018463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.007649645209312439</internalNodes>
          <leafValues>-0.17472103238105774 0.33104878664016724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.11361713707447052</internalNodes>
          <leafValues>-0.7386497259140015 0.08323269337415695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.0006943615153431892</internalNodes>
          <leafValues>0.3662070333957672 -0.17307446897029877</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.0009976467117667198</internalNodes>
          <leafValues>0.5459113121032715 -0.10384583473205566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 -0.01794975996017456</internalNodes>
          <leafValues>0.31438958644866943 -0.2066677361726761</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.2122395038604736</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 19 -0.2842089831829071</internalNodes>
          <leafValues>0.7193947434425354 -0.30532214045524597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 0.004947073757648468</internalNodes>
          <leafValues>-0.15780013799667358 0.49220600724220276</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.002761431038379669</internalNodes>
          <leafValues>0.49447885155677795 -0.25489068031311035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.00214308500289917</internalNodes>
          <leafValues>0.17569014430046082 -0.49583548307418823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.0020522214472293854</internalNodes>
          <leafValues>0.48517873883247375 -0.1514909416437149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.0022389423102140427</internalNodes>
          <leafValues>0.5543658137321472 -0.09213802218437195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.000691466499119997</internalNodes>
          <leafValues>0.4101381301879883 -0.15655328333377838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.0012520141899585724</internalNodes>
          <leafValues>-0.1453568935394287 0.5193123817443848</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 0.0035190321505069733</internalNodes>
          <leafValues>-0.15639472007751465 0.40172070264816284</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 0.09640955924987793</internalNodes>
          <leafValues>-0.175214022397995 0.38969123363494873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.001352362334728241</internalNodes>
          <leafValues>0.333719402551651 -0.18257974088191986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.002320423722267151</internalNodes>
          <leafValues>0.36897507309913635 -0.16524645686149597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.0007707504555583</internalNodes>
          <leafValues>-0.1322801113128662 0.41795745491981506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.08120453357696533</internalNodes>
          <leafValues>-0.7878132462501526 0.06999366730451584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 0.004539012908935547</internalNodes>
          <leafValues>-0.16428209841251373 0.39040523767471313</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 0.0022080987691879272</internalNodes>
          <leafValues>-0.16333791613578796 0.31663140654563904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.02134057879447937</internalNodes>
          <leafValues>0.0791158676147461 -0.5782994627952576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.0816694051027298</internalNodes>
          <leafValues>0.45874959230422974 -0.11924084275960922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.0021322015672922134</internalNodes>
          <leafValues>-0.11701631546020508 0.4371328055858612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.04834313690662384</internalNodes>
          <leafValues>0.06744848191738129 -0.861535906791687</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.2076568603515625</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 35 -0.20078778266906738</internalNodes>
          <leafValues>0.7675213813781738 -0.2539404630661011</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.0019833073019981384</internalNodes>
          <leafValues>0.2897092401981354 -0.22166043519973755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.0048414114862680435</internalNodes>
          <leafValues>0.5274525880813599 -0.12373680621385574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.005869254469871521</internalNodes>
          <leafValues>-0.2175235152244568 0.4697239100933075</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.003376908600330353</internalNodes>
          <leafValues>0.2787799835205078 -0.19133669137954712</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.07407370209693909</internalNodes>
          <leafValues>0.09447447955608368 -0.7008737921714783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.04291686415672302</internalNodes>
          <leafValues>-0.11477319896221161 0.41492968797683716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.06679427623748779</internalNodes>
          <leafValues>0.36642342805862427 -0.12556877732276917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.0009878017008304596</internalNodes>
          <leafValues>0.2969020903110504 -0.1810484528541565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.049999624490737915</internalNodes>
          <leafValues>0.3286318778991699 -0.1504112333059311</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.004177641123533249</internalNodes>
          <leafValues>0.38315364718437195 -0.11466723680496216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 -0.0046138763427734375</internalNodes>
          <leafValues>0.18833956122398376 -0.30086052417755127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.005009792745113373</internalNodes>
          <leafValues>0.34906303882598877 -0.13165020942687988</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.01088954508304596</internalNodes>
          <leafValues>0.4991459846496582 -0.09894213080406189</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.0898704007267952</internalNodes>
          <leafValues>-0.6718301177024841 0.10298196971416473</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 0.032091110944747925</internalNodes>
          <leafValues>-0.22691087424755096 0.20559480786323547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 -0.0629882961511612</internalNodes>
          <leafValues>-0.694248378276825 0.06029937416315079</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 0.016213923692703247</internalNodes>
          <leafValues>0.07590308785438538 -0.5264453291893005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.007915947586297989</internalNodes>
          <leafValues>0.371569961309433 -0.11613716185092926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.0868084654211998</internalNodes>
          <leafValues>-0.627170205116272 0.06921882927417755</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.0043353550136089325</internalNodes>
          <leafValues>-0.15429437160491943 0.2503543496131897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 0.024015530943870544</internalNodes>
          <leafValues>0.07421238720417023 -0.6207477450370789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 0.0010901857167482376</internalNodes>
          <leafValues>-0.13063372671604156 0.3084318935871124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.0017137480899691582</internalNodes>
          <leafValues>-0.055173274129629135 0.5212047100067139</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 0.005027763545513153</internalNodes>
          <leafValues>-0.1373337358236313 0.25944188237190247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.016278505325317383</internalNodes>
          <leafValues>-0.19935356080532074 0.19158509373664856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 0.015383832156658173</internalNodes>
          <leafValues>0.06642933934926987 -0.7774239778518677</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 156 0.005249977111816406</internalNodes>
          <leafValues>-0.1144455075263977 0.37143874168395996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 -0.001732856035232544</internalNodes>
          <leafValues>0.24303805828094482 -0.14197692275047302</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.024792268872261047</internalNodes>
          <leafValues>0.3188978135585785 -0.11269980669021606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.03339359164237976</internalNodes>
          <leafValues>0.06075858324766159 -0.5761502385139465</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.183359146118164</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 29 -0.324941486120224</internalNodes>
          <leafValues>0.706250011920929 -0.26155227422714233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.09241975843906403</internalNodes>
          <leafValues>0.4755347669124603 -0.1455547958612442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 0.003145245835185051</internalNodes>
          <leafValues>-0.09839577972888947 0.5520585775375366</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.008450992405414581</internalNodes>
          <leafValues>0.3753286600112915 -0.11237157881259918</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.00455990806221962</internalNodes>
          <leafValues>-0.18160665035247803 0.4022667706012726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.008363217115402222</internalNodes>
          <leafValues>0.24308446049690247 -0.19012008607387543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 0.054618895053863525</internalNodes>
          <leafValues>-0.19655166566371918 0.22757463157176971</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.2924652397632599</internalNodes>
          <leafValues>-0.6468783020973206 0.09579096734523773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 0.0031001344323158264</internalNodes>
          <leafValues>-0.10280156880617142 0.38818514347076416</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 -0.0006731292232871056</internalNodes>
          <leafValues>0.34912434220314026 -0.12222558259963989</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.025945499539375305</internalNodes>
          <leafValues>-0.163641557097435 0.24727346003055573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 -0.05985549837350845</internalNodes>
          <leafValues>-0.641076385974884 0.06935595721006393</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 0.005538135766983032</internalNodes>
          <leafValues>-0.13898873329162598 0.3293968141078949</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 -0.019955620169639587</internalNodes>
          <leafValues>-0.5555165410041809 0.09246933460235596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 0.10531476140022278</internalNodes>
          <leafValues>-0.12175851315259933 0.36905959248542786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.0029337629675865173</internalNodes>
          <leafValues>-0.07480880618095398 0.49652960896492004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.044604748487472534</internalNodes>
          <leafValues>-0.11933024972677231 0.34704819321632385</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 0.04598131775856018</internalNodes>
          <leafValues>0.08626320958137512 -0.43310946226119995</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.0010692980140447617</internalNodes>
          <leafValues>0.440386027097702 -0.08877191692590714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.005571216344833374</internalNodes>
          <leafValues>0.08454610407352448 -0.5072352290153503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.0033960361033678055</internalNodes>
          <leafValues>0.34198489785194397 -0.11480028182268143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 0.06668788194656372</internalNodes>
          <leafValues>0.08426715433597565 -0.43638840317726135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.055154189467430115</internalNodes>
          <leafValues>0.3440646529197693 -0.1049576848745346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 -0.019074901938438416</internalNodes>
          <leafValues>0.22142712771892548 -0.16558977961540222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.0031643398106098175</internalNodes>
          <leafValues>0.3022553324699402 -0.13480326533317566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 -0.037046998739242554</internalNodes>
          <leafValues>-0.5247088074684143 0.07817240059375763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.004092000424861908</internalNodes>
          <leafValues>-0.13265551626682281 0.32888248562812805</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.005526378750801086</internalNodes>
          <leafValues>0.2840206027030945 -0.12557663023471832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.0011127479374408722</internalNodes>
          <leafValues>-0.2665084898471832 0.12465810775756836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.0009834356606006622</internalNodes>
          <leafValues>0.24074512720108032 -0.1517198532819748</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.008226968348026276</internalNodes>
          <leafValues>0.36429375410079956 -0.09329187870025635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.000715598464012146</internalNodes>
          <leafValues>-0.134154811501503 0.2558354139328003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.05634304881095886</internalNodes>
          <leafValues>0.07193630933761597 -0.5291567444801331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 -0.01878226548433304</internalNodes>
          <leafValues>-0.7612911462783813 0.040930576622486115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.04789082705974579</internalNodes>
          <leafValues>-0.5124723315238953 0.05941326543688774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.0020644627511501312</internalNodes>
          <leafValues>0.5848479270935059 -0.059293534606695175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.0043343110010027885</internalNodes>
          <leafValues>-0.5680704712867737 0.06314774602651596</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.122779369354248</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 128 0.17670398950576782</internalNodes>
          <leafValues>-0.3344632685184479 0.41947224736213684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 -0.07331103086471558</internalNodes>
          <leafValues>0.3270232379436493 -0.23187634348869324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.051945604383945465</internalNodes>
          <leafValues>-0.6788764595985413 0.08290144801139832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.0049295574426651</internalNodes>
          <leafValues>0.40707945823669434 -0.12031424045562744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 0.0027204565703868866</internalNodes>
          <leafValues>-0.14699003100395203 0.3126744031906128</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.00844663381576538</internalNodes>
          <leafValues>0.38923975825309753 -0.18258263170719147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.004515634849667549</internalNodes>
          <leafValues>0.39541342854499817 -0.08379686623811722</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.0011820793151855469</internalNodes>
          <leafValues>0.1110091283917427 -0.37142252922058105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.00237140990793705</internalNodes>
          <leafValues>0.33405593037605286 -0.11155998706817627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 -0.015782471746206284</internalNodes>
          <leafValues>0.4653613269329071 -0.0920558050274849</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.0037803128361701965</internalNodes>
          <leafValues>0.11568691581487656 -0.2933316230773926</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.00137386005371809</internalNodes>
          <leafValues>-0.0739610493183136 0.3843226432800293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.03571280837059021</internalNodes>
          <leafValues>-0.10513059049844742 0.3379790186882019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.051453202962875366</internalNodes>
          <leafValues>0.3069431483745575 -0.11996772885322571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.08636852353811264</internalNodes>
          <leafValues>-0.7551743388175964 0.03420708328485489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 0.008586831390857697</internalNodes>
          <leafValues>0.09207884222269058 -0.3349032402038574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.04313260316848755</internalNodes>
          <leafValues>0.052583519369363785 -0.7434964179992676</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.0023039430379867554</internalNodes>
          <leafValues>0.11219573020935059 -0.2722508907318115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.002429541200399399</internalNodes>
          <leafValues>-0.1270088404417038 0.2805439829826355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.0032773856073617935</internalNodes>
          <leafValues>0.33873048424720764 -0.1260140836238861</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 0.011611275374889374</internalNodes>
          <leafValues>0.10800930857658386 -0.33612003922462463</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.0013630455359816551</internalNodes>
          <leafValues>-0.14599394798278809 0.27167806029319763</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.005151107907295227</internalNodes>
          <leafValues>0.07420271635055542 -0.5249537825584412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.0011509507894515991</internalNodes>
          <leafValues>0.28775331377983093 -0.10231928527355194</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 -0.020839080214500427</internalNodes>
          <leafValues>-0.34780141711235046 0.0880003347992897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.0008568186312913895</internalNodes>
          <leafValues>-0.23278269171714783 0.1399231106042862</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.06252595037221909</internalNodes>
          <leafValues>-0.5793270468711853 0.04814598336815834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.03310370445251465</internalNodes>
          <leafValues>0.14061154425144196 -0.2169511914253235</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 -0.1726025938987732</internalNodes>
          <leafValues>0.5332555174827576 -0.05252490192651749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 -0.21710070967674255</internalNodes>
          <leafValues>-0.8115779161453247 0.042845577001571655</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.004857838153839111</internalNodes>
          <leafValues>-0.1136457622051239 0.3092542588710785</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 0.025403961539268494</internalNodes>
          <leafValues>0.04811820760369301 -0.6995772123336792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.001909010112285614</internalNodes>
          <leafValues>-0.08948713541030884 0.36966821551322937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 -0.3385818600654602</internalNodes>
          <leafValues>0.727952241897583 -0.036409515887498856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.04092895984649658</internalNodes>
          <leafValues>0.22595937550067902 -0.14670032262802124</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.010405298322439194</internalNodes>
          <leafValues>-0.6283059120178223 0.047012776136398315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0010872026905417442</internalNodes>
          <leafValues>0.27034980058670044 -0.11834808439016342</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.1199363470077515</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.05642879009246826</internalNodes>
          <leafValues>0.716946005821228 -0.22126929461956024</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.013238713145256042</internalNodes>
          <leafValues>-0.16105082631111145 0.3065996468067169</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 -0.015346944332122803</internalNodes>
          <leafValues>0.16615742444992065 -0.2911815643310547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.0009183017536997795</internalNodes>
          <leafValues>-0.19128063321113586 0.24226342141628265</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.02150747925043106</internalNodes>
          <leafValues>-0.48086321353912354 0.08333078026771545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.0010104533284902573</internalNodes>
          <leafValues>-0.09789521992206573 0.3849959075450897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 -0.13263073563575745</internalNodes>
          <leafValues>0.4936172664165497 -0.03496052697300911</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.029900535941123962</internalNodes>
          <leafValues>-0.10589366406202316 0.40370887517929077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.0013918187469244003</internalNodes>
          <leafValues>0.2755639851093292 -0.14823012053966522</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.0018479814752936363</internalNodes>
          <leafValues>-0.09438793361186981 0.44556924700737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.03887367248535156</internalNodes>
          <leafValues>-0.7648501396179199 0.06871169060468674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 0.0017813891172409058</internalNodes>
          <leafValues>0.07001299411058426 -0.350544810295105</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.0269925594329834</internalNodes>
          <leafValues>0.168389230966568 -0.18240642547607422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.17010265588760376</internalNodes>
          <leafValues>0.05913461744785309 -0.7817363142967224</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.001547668594866991</internalNodes>
          <leafValues>0.42522406578063965 -0.08090156316757202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.00930703803896904</internalNodes>
          <leafValues>-0.09851057082414627 0.3889918327331543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.006627984344959259</internalNodes>
          <leafValues>-0.10251732170581818 0.3141229748725891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -0.0010977620258927345</internalNodes>
          <leafValues>-0.2800227105617523 0.10963914543390274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 0.025440096855163574</internalNodes>
          <leafValues>0.04694268852472305 -0.565913200378418</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.018632836639881134</internalNodes>
          <leafValues>-0.081232950091362 0.3926143944263458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.126434326171875</internalNodes>
          <leafValues>-0.6767508387565613 0.05414481833577156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 0.0114494189620018</internalNodes>
          <leafValues>-0.12279466539621353 0.26001763343811035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.07281240075826645</internalNodes>
          <leafValues>-0.7363211512565613 0.03951617702841759</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.0004088766872882843</internalNodes>
          <leafValues>-0.2876182496547699 0.0890958309173584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.0041780173778533936</internalNodes>
          <leafValues>0.044599827378988266 -0.6174623370170593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 -0.0007654009386897087</internalNodes>
          <leafValues>0.28061366081237793 -0.09863992780447006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.4891824722290039</internalNodes>
          <leafValues>-0.7143380045890808 0.04003096744418144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.0160800963640213</internalNodes>
          <leafValues>0.03862866759300232 -0.5338616967201233</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 0.0012378036044538021</internalNodes>
          <leafValues>-0.07776777446269989 0.3724375367164612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 0.0013067927211523056</internalNodes>
          <leafValues>-0.10821323096752167 0.2717215418815613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 -0.04121429845690727</internalNodes>
          <leafValues>-0.6097031235694885 0.05096502974629402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.13773676753044128</internalNodes>
          <leafValues>0.27235931158065796 -0.10430552810430527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 -0.0470639243721962</internalNodes>
          <leafValues>-0.513806164264679 0.06458129733800888</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.0022968053817749023</internalNodes>
          <leafValues>0.10597854107618332 -0.2933617830276489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.006814485415816307</internalNodes>
          <leafValues>0.45545706152915955 -0.07982420921325684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 0.00034028058871626854</internalNodes>
          <leafValues>-0.11160615086555481 0.26119059324264526</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.01900455355644226</internalNodes>
          <leafValues>-0.16438916325569153 0.17761743068695068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.06355467438697815</internalNodes>
          <leafValues>0.390954852104187 -0.10047764331102371</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.00172464270144701</internalNodes>
          <leafValues>0.26268240809440613 -0.09517762064933777</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.007356284186244011</internalNodes>
          <leafValues>0.06437080353498459 -0.405843049287796</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.0008993917144834995</internalNodes>
          <leafValues>0.3472287356853485 -0.08563531935214996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.03985682129859924</internalNodes>
          <leafValues>-0.6529967784881592 0.04159831255674362</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.2136492729187012</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 46 -0.22399276494979858</internalNodes>
          <leafValues>0.39274612069129944 -0.2678571343421936</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.06877544522285461</internalNodes>
          <leafValues>0.31321319937705994 -0.16582541167736053</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.002388373017311096</internalNodes>
          <leafValues>-0.09531287848949432 0.4669571816921234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.002383466809988022</internalNodes>
          <leafValues>0.31820207834243774 -0.18810386955738068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.007618658244609833</internalNodes>
          <leafValues>0.35266682505607605 -0.10251510143280029</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.008368618786334991</internalNodes>
          <leafValues>-0.12253860384225845 0.33658379316329956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 0.5300484895706177</internalNodes>
          <leafValues>-0.03650173172354698 0.6152024269104004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 0.003487108275294304</internalNodes>
          <leafValues>0.07038324326276779 -0.48346635699272156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.001224691979587078</internalNodes>
          <leafValues>-0.08141925930976868 0.3500891625881195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.004065893590450287</internalNodes>
          <leafValues>0.1210528239607811 -0.2712435722351074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 0.03561024367809296</internalNodes>
          <leafValues>-0.060522351413965225 0.46937382221221924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.0017934972420334816</internalNodes>
          <leafValues>0.3575182557106018 -0.10515526682138443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 -0.007660809904336929</internalNodes>
          <leafValues>0.5445738434791565 -0.04681123048067093</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 0.0047340914607048035</internalNodes>
          <leafValues>-0.1024436354637146 0.2591029703617096</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.007681354880332947</internalNodes>
          <leafValues>0.2689416706562042 -0.13382601737976074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.001484464854001999</internalNodes>
          <leafValues>0.18504278361797333 -0.16379164159297943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 -0.0019980743527412415</internalNodes>
          <leafValues>0.23768503963947296 -0.1322745680809021</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0401470810174942</internalNodes>
          <leafValues>-0.4498540163040161 0.07849281281232834</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.014353953301906586</internalNodes>
          <leafValues>-0.5029725432395935 0.05526576191186905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 0.04855626821517944</internalNodes>
          <leafValues>0.06434383243322372 -0.47743725776672363</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.05749307572841644</internalNodes>
          <leafValues>-0.5454956889152527 0.04986119642853737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 -0.0018395371735095978</internalNodes>
          <leafValues>0.24693703651428223 -0.1200900748372078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 -0.005022257566452026</internalNodes>
          <leafValues>0.3837834894657135 -0.07102310657501221</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 0.002947712317109108</internalNodes>
          <leafValues>0.07922768592834473 -0.3881587088108063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 0.000883827917277813</internalNodes>
          <leafValues>-0.09295196086168289 0.329486608505249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.0027706753462553024</internalNodes>
          <leafValues>0.38499873876571655 -0.11689796298742294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0016311295330524445</internalNodes>
          <leafValues>-0.2534595727920532 0.1307828277349472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 0.004022769629955292</internalNodes>
          <leafValues>0.07795828580856323 -0.34290313720703125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.001114637590944767</internalNodes>
          <leafValues>-0.07964138686656952 0.4214143753051758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.016505204141139984</internalNodes>
          <leafValues>0.038426473736763 -0.8042266368865967</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 -0.0018332954496145248</internalNodes>
          <leafValues>-0.3058129549026489 0.07454701513051987</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.02980192005634308</internalNodes>
          <leafValues>-0.6176387667655945 0.04559019207954407</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.0024213790893554688</internalNodes>
          <leafValues>0.3232932388782501 -0.10502485930919647</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.012399226427078247</internalNodes>
          <leafValues>0.3327622413635254 -0.08861511200666428</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 -0.009627830237150192</internalNodes>
          <leafValues>0.3134238123893738 -0.08677665889263153</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.0003046169877052307</internalNodes>
          <leafValues>0.14219464361667633 -0.18932563066482544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.002071637660264969</internalNodes>
          <leafValues>-0.10894753038883209 0.24852831661701202</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.13924047350883484</internalNodes>
          <leafValues>-0.0538305789232254 0.5402732491493225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.024707123637199402</internalNodes>
          <leafValues>-0.08908132463693619 0.27307382225990295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.0028330450877547264</internalNodes>
          <leafValues>-0.06834901124238968 0.37507495284080505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.0035660825669765472</internalNodes>
          <leafValues>0.09381888061761856 -0.27912184596061707</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.0009467434138059616</internalNodes>
          <leafValues>-0.3082433044910431 0.07748033106327057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.4554048180580139</internalNodes>
          <leafValues>0.8467802405357361 -0.028735868632793427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 0.0028156638145446777</internalNodes>
          <leafValues>-0.127651646733284 0.20722514390945435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.0032563358545303345</internalNodes>
          <leafValues>-0.326933354139328 0.07874253392219543</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.11219999194145203</internalNodes>
          <leafValues>-0.621802031993866 0.04334981366991997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.0015733130276203156</internalNodes>
          <leafValues>0.3731362223625183 -0.07614955306053162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.06415071338415146</internalNodes>
          <leafValues>-0.5589902400970459 0.05312785878777504</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.1678199768066406</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 19 -0.32791024446487427</internalNodes>
          <leafValues>0.5956873297691345 -0.2693935036659241</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 0.021109148859977722</internalNodes>
          <leafValues>-0.18376004695892334 0.31025466322898865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.018954966217279434</internalNodes>
          <leafValues>0.6224965453147888 -0.05379701033234596</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.012478623539209366</internalNodes>
          <leafValues>0.37048062682151794 -0.10858715325593948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.006341069936752319</internalNodes>
          <leafValues>0.340133935213089 -0.1322908252477646</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.01131805032491684</internalNodes>
          <leafValues>-0.1344098448753357 0.29451465606689453</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.08812860399484634</internalNodes>
          <leafValues>-0.5628958940505981 0.06800287961959839</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.014860540628433228</internalNodes>
          <leafValues>0.04383935406804085 -0.6737862229347229</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.01750897616147995</internalNodes>
          <leafValues>-0.6650888323783875 0.06302392482757568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 0.0012359339743852615</internalNodes>
          <leafValues>-0.13919198513031006 0.24057123064994812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.004246249794960022</internalNodes>
          <leafValues>0.18739216029644012 -0.1687653809785843</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 0.0004238174296915531</internalNodes>
          <leafValues>0.0837157815694809 -0.36337611079216003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 -0.0008480437099933624</internalNodes>
          <leafValues>-0.23609396815299988 0.11971217393875122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 0.0014491584151983261</internalNodes>
          <leafValues>0.08395694196224213 -0.34749290347099304</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.002291543409228325</internalNodes>
          <leafValues>-0.1221945509314537 0.2607686221599579</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.001911231316626072</internalNodes>
          <leafValues>0.31940940022468567 -0.08287344872951508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.038134485483169556</internalNodes>
          <leafValues>0.04169951751828194 -0.846284031867981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 0.006989412009716034</internalNodes>
          <leafValues>-0.09716849029064178 0.3073660731315613</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 0.0007146894931793213</internalNodes>
          <leafValues>0.09584596008062363 -0.3051718473434448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 0.006063595414161682</internalNodes>
          <leafValues>0.08758898824453354 -0.274743914604187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.0011249668896198273</internalNodes>
          <leafValues>0.3413846492767334 -0.07764915376901627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.00700688362121582</internalNodes>
          <leafValues>-0.07279402762651443 0.34746769070625305</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.001725815236568451</internalNodes>
          <leafValues>0.08348559588193893 -0.3542673885822296</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.003937438130378723</internalNodes>
          <leafValues>-0.1165056899189949 0.26800787448883057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.005246274173259735</internalNodes>
          <leafValues>-0.07393842190504074 0.3738712966442108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.009933426976203918</internalNodes>
          <leafValues>0.0973760187625885 -0.3436458110809326</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.10785454511642456</internalNodes>
          <leafValues>-0.6892650723457336 0.026010924950242043</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.0027929209172725677</internalNodes>
          <leafValues>-0.28921326994895935 0.08870577067136765</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.3587265610694885</internalNodes>
          <leafValues>0.7027751207351685 -0.027989409863948822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 -0.002040560357272625</internalNodes>
          <leafValues>0.30812975764274597 -0.06987372785806656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.0020222635939717293</internalNodes>
          <leafValues>0.05602579563856125 -0.416061133146286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.004191681742668152</internalNodes>
          <leafValues>-0.10940474271774292 0.22838076949119568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 0.0015103816986083984</internalNodes>
          <leafValues>-0.14571939408779144 0.1781233251094818</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.004862479865550995</internalNodes>
          <leafValues>-0.5349944233894348 0.0397341288626194</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 0.07034975290298462</internalNodes>
          <leafValues>0.08153203874826431 -0.270356148481369</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.02475416660308838</internalNodes>
          <leafValues>0.2544019818305969 -0.08863108605146408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.007941573858261108</internalNodes>
          <leafValues>-0.1560993194580078 0.15027478337287903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 0.10023468732833862</internalNodes>
          <leafValues>0.07546006143093109 -0.3710149824619293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 0.004231467843055725</internalNodes>
          <leafValues>0.08897961676120758 -0.2347947210073471</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.04592228680849075</internalNodes>
          <leafValues>0.026678482070565224 -0.7730514407157898</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.005779780447483063</internalNodes>
          <leafValues>0.2609926164150238 -0.0905880481004715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.005275458097457886</internalNodes>
          <leafValues>0.311282753944397 -0.08348904550075531</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.002242099493741989</internalNodes>
          <leafValues>-0.24280069768428802 0.09823764115571976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.0046702101826667786</internalNodes>
          <leafValues>-0.5181929469108582 0.036995336413383484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.0791613906621933</internalNodes>
          <leafValues>0.1948576122522354 -0.11743317544460297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 0.0005310121923685074</internalNodes>
          <leafValues>-0.13441482186317444 0.190545916557312</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.0007518194615840912</internalNodes>
          <leafValues>0.23634855449199677 -0.10158881545066833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.0008106576278805733</internalNodes>
          <leafValues>0.18904709815979004 -0.104054756462574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 0.0005776304751634598</internalNodes>
          <leafValues>-0.09619128704071045 0.22854606807231903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.000987526960670948</internalNodes>
          <leafValues>0.07513502985239029 -0.30956539511680603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.023288816213607788</internalNodes>
          <leafValues>-0.25423598289489746 0.08089902997016907</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 0.0016983859241008759</internalNodes>
          <leafValues>-0.12775272130966187 0.20960484445095062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 0.005647873505949974</internalNodes>
          <leafValues>0.03256504610180855 -0.7460972666740417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 0.0028329268097877502</internalNodes>
          <leafValues>0.030457524582743645 -0.6017922759056091</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 13 -1.</_>
        <_>1 0 1 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 10 15 -1.</_>
        <_>5 0 5 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 11 -1.</_>
        <_>10 0 10 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 16 12 -1.</_>
        <_>0 6 16 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 12 -1.</_>
        <_>0 6 20 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 20 18 -1.</_>
        <_>0 6 20 6 3.</_>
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
        <_>0 4 9 15 -1.</_>
        <_>3 4 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 15 10 -1.</_>
        <_>0 14 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 2 4 -1.</_>
        <_>0 11 1 2 2.</_>
        <_>1 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 2 6 -1.</_>
        <_>0 12 1 3 2.</_>
        <_>1 15 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 1 6 -1.</_>
        <_>1 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 12 -1.</_>
        <_>1 0 1 6 2.</_>
        <_>2 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 18 18 -1.</_>
        <_>1 8 18 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 12 1 -1.</_>
        <_>5 4 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 2 6 -1.</_>
        <_>2 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 9 3 3 -1.</_>
        <_>2 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 3 1 -1.</_>
        <_>2 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 8 8 -1.</_>
        <_>5 10 4 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 18 8 -1.</_>
        <_>7 10 6 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 13 9 -1.</_>
        <_>1 14 13 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 18 1 -1.</_>
        <_>7 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 16 2 1 -1.</_>
        <_>2 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 18 -1.</_>
        <_>5 1 3 18 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 2 8 -1.</_>
        <_>2 2 1 4 2.</_>
        <_>3 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 12 4 -1.</_>
        <_>6 2 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 15 2 -1.</_>
        <_>7 2 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 15 3 -1.</_>
        <_>7 2 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 2 10 -1.</_>
        <_>2 4 1 5 2.</_>
        <_>3 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 15 12 -1.</_>
        <_>7 6 5 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 6 7 -1.</_>
        <_>4 7 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 2 10 -1.</_>
        <_>2 8 1 5 2.</_>
        <_>3 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 8 14 5 -1.</_>
        <_>9 8 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 10 7 -1.</_>
        <_>7 9 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 2 2 -1.</_>
        <_>2 11 2 1 2.</_>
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
        <_>3 2 15 3 -1.</_>
        <_>8 2 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 12 5 -1.</_>
        <_>7 3 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 4 6 3 -1.</_>
        <_>5 4 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 9 3 -1.</_>
        <_>6 5 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 9 4 -1.</_>
        <_>6 5 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 15 10 -1.</_>
        <_>3 11 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 13 9 -1.</_>
        <_>3 11 13 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 6 7 -1.</_>
        <_>6 9 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 11 15 4 -1.</_>
        <_>8 11 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 16 2 -1.</_>
        <_>4 1 16 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 12 17 -1.</_>
        <_>8 2 4 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 6 12 -1.</_>
        <_>7 3 3 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 12 2 -1.</_>
        <_>8 4 4 2 3.</_>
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
        <_>5 0 2 1 -1.</_>
        <_>6 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 5 4 -1.</_>
        <_>5 2 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 12 20 -1.</_>
        <_>5 10 12 10 2.</_>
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
        <_>5 1 8 15 -1.</_>
        <_>5 6 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 12 5 -1.</_>
        <_>9 2 4 5 3.</_>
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
        <_>5 3 12 4 -1.</_>
        <_>9 3 4 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 11 4 -1.</_>
        <_>5 5 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 4 10 -1.</_>
        <_>5 4 2 5 2.</_>
        <_>7 9 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 15 8 -1.</_>
        <_>10 4 5 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 7 12 -1.</_>
        <_>5 8 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 12 3 -1.</_>
        <_>9 5 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 9 1 -1.</_>
        <_>8 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 4 2 -1.</_>
        <_>5 7 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 4 12 -1.</_>
        <_>7 7 2 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 6 4 -1.</_>
        <_>8 9 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 9 9 -1.</_>
        <_>8 10 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 5 4 -1.</_>
        <_>5 12 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 15 4 -1.</_>
        <_>10 11 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 11 10 6 -1.</_>
        <_>5 14 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 9 6 -1.</_>
        <_>5 15 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 12 10 6 -1.</_>
        <_>5 15 10 3 2.</_>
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
        <_>5 14 9 2 -1.</_>
        <_>5 15 9 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 3 2 -1.</_>
        <_>6 15 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 3 6 -1.</_>
        <_>7 0 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 3 3 -1.</_>
        <_>7 2 1 3 3.</_>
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
        <_>6 2 4 10 -1.</_>
        <_>6 2 2 5 2.</_>
        <_>8 7 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 12 6 -1.</_>
        <_>10 2 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 7 4 -1.</_>
        <_>6 4 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 2 10 -1.</_>
        <_>6 4 1 5 2.</_>
        <_>7 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 2 12 -1.</_>
        <_>6 8 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 14 -1.</_>
        <_>6 12 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 11 10 -1.</_>
        <_>6 10 11 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 9 2 -1.</_>
        <_>9 6 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 9 -1.</_>
        <_>8 7 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 12 -1.</_>
        <_>6 13 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 6 1 -1.</_>
        <_>8 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 6 8 -1.</_>
        <_>6 13 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 8 8 -1.</_>
        <_>6 14 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 2 2 -1.</_>
        <_>6 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 2 3 -1.</_>
        <_>7 12 1 3 2.</_>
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
        <_>7 0 3 7 -1.</_>
        <_>8 0 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 2 14 -1.</_>
        <_>8 0 1 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 7 -1.</_>
        <_>9 0 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 6 6 -1.</_>
        <_>7 2 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 3 6 -1.</_>
        <_>8 1 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 6 2 -1.</_>
        <_>7 2 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 2 8 -1.</_>
        <_>7 2 1 4 2.</_>
        <_>8 6 1 4 2.</_>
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
        <_>7 2 8 6 -1.</_>
        <_>7 4 8 2 3.</_>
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
        <_>7 3 3 3 -1.</_>
        <_>8 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 3 4 -1.</_>
        <_>8 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 2 8 -1.</_>
        <_>7 3 1 4 2.</_>
        <_>8 7 1 4 2.</_>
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
        <_>7 4 11 16 -1.</_>
        <_>7 12 11 8 2.</_>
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
        <_>7 5 2 8 -1.</_>
        <_>7 5 1 4 2.</_>
        <_>8 9 1 4 2.</_>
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
        <_>7 6 2 4 -1.</_>
        <_>7 6 1 2 2.</_>
        <_>8 8 1 2 2.</_>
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
        <_>7 7 6 4 -1.</_>
        <_>9 7 2 4 3.</_>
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
        <_>7 8 6 3 -1.</_>
        <_>9 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 5 2 -1.</_>
        <_>7 9 5 1 2.</_>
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
        <_>7 9 2 10 -1.</_>
        <_>7 14 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 9 4 -1.</_>
        <_>10 11 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 16 2 2 -1.</_>
        <_>7 16 1 1 2.</_>
        <_>8 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 3 5 -1.</_>
        <_>9 0 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 3 8 -1.</_>
        <_>9 1 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 4 6 -1.</_>
        <_>8 3 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 10 17 -1.</_>
        <_>13 1 5 17 2.</_>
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
        <_>8 2 3 4 -1.</_>
        <_>9 2 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 7 -1.</_>
        <_>9 2 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 12 5 -1.</_>
        <_>14 2 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 8 12 -1.</_>
        <_>8 6 8 4 3.</_>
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
        <_>8 3 3 3 -1.</_>
        <_>9 3 1 3 3.</_>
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
        <_>8 3 10 9 -1.</_>
        <_>13 3 5 9 2.</_>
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
        <_>8 4 4 2 -1.</_>
        <_>8 5 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 5 4 -1.</_>
        <_>8 6 5 2 2.</_>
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
        <_>8 5 8 4 -1.</_>
        <_>12 5 4 4 2.</_>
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
        <_>8 6 4 4 -1.</_>
        <_>10 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 6 7 -1.</_>
        <_>10 6 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 2 1 -1.</_>
        <_>9 7 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 6 -1.</_>
        <_>10 7 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 6 9 -1.</_>
        <_>10 7 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 10 -1.</_>
        <_>8 14 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 8 6 -1.</_>
        <_>8 12 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 3 3 -1.</_>
        <_>8 11 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 5 9 -1.</_>
        <_>8 13 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 8 8 -1.</_>
        <_>8 14 8 4 2.</_>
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
        <_>8 11 3 3 -1.</_>
        <_>8 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 6 3 -1.</_>
        <_>8 13 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 8 3 -1.</_>
        <_>8 13 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 12 6 -1.</_>
        <_>8 16 12 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 2 2 -1.</_>
        <_>8 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 18 2 2 -1.</_>
        <_>8 18 1 1 2.</_>
        <_>9 19 1 1 2.</_>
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
        <_>9 0 2 8 -1.</_>
        <_>9 0 1 4 2.</_>
        <_>10 4 1 4 2.</_>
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
        <_>9 1 3 3 -1.</_>
        <_>10 1 1 3 3.</_>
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
        <_>9 2 2 6 -1.</_>
        <_>9 2 1 3 2.</_>
        <_>10 5 1 3 2.</_>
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
        <_>9 3 3 3 -1.</_>
        <_>10 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 3 5 -1.</_>
        <_>10 3 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 5 -1.</_>
        <_>10 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 2 3 -1.</_>
        <_>9 5 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 2 16 -1.</_>
        <_>9 12 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 4 11 -1.</_>
        <_>11 4 2 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 3 16 -1.</_>
        <_>9 12 3 8 2.</_>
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
        <_>9 5 3 4 -1.</_>
        <_>10 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 6 13 -1.</_>
        <_>11 5 2 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 5 15 -1.</_>
        <_>9 10 5 5 3.</_>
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
        <_>9 6 3 2 -1.</_>
        <_>10 6 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 3 -1.</_>
        <_>10 6 1 3 3.</_>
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
        <_>9 6 3 2 -1.</_>
        <_>9 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 6 3 12 -1.</_>
        <_>9 12 3 6 2.</_>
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
        <_>9 12 2 3 -1.</_>
        <_>9 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 5 3 -1.</_>
        <_>9 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 1 3 -1.</_>
        <_>9 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 3 6 -1.</_>
        <_>10 13 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 7 -1.</_>
        <_>10 13 1 7 2.</_>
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
        <_>9 13 4 4 -1.</_>
        <_>11 13 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 6 3 -1.</_>
        <_>9 14 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 2 3 -1.</_>
        <_>9 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 1 3 -1.</_>
        <_>9 16 1 1 3.</_>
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
        <_>9 16 4 4 -1.</_>
        <_>9 16 2 2 2.</_>
        <_>11 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 8 12 -1.</_>
        <_>14 0 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 8 15 -1.</_>
        <_>14 1 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 1 -1.</_>
        <_>11 2 1 1 3.</_>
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
        <_>10 3 2 10 -1.</_>
        <_>10 3 1 5 2.</_>
        <_>11 8 1 5 2.</_>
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
        <_>10 5 5 15 -1.</_>
        <_>10 10 5 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 4 6 -1.</_>
        <_>12 7 2 6 2.</_>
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
        <_>10 8 8 10 -1.</_>
        <_>14 8 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 4 3 -1.</_>
        <_>10 10 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 4 6 -1.</_>
        <_>10 14 4 3 2.</_>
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
        <_>10 13 1 3 -1.</_>
        <_>10 14 1 1 3.</_>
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
        <_>10 13 2 3 -1.</_>
        <_>10 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 3 2 -1.</_>
        <_>10 14 3 1 2.</_>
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
        <_>10 16 2 2 -1.</_>
        <_>10 16 1 1 2.</_>
        <_>11 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 1 3 -1.</_>
        <_>10 18 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 2 2 -1.</_>
        <_>10 17 1 1 2.</_>
        <_>11 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 6 17 -1.</_>
        <_>14 0 3 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 2 8 -1.</_>
        <_>11 1 1 4 2.</_>
        <_>12 5 1 4 2.</_>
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
        <_>11 2 8 15 -1.</_>
        <_>15 2 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 2 1 -1.</_>
        <_>12 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 2 2 -1.</_>
        <_>11 4 1 1 2.</_>
        <_>12 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 2 4 -1.</_>
        <_>11 6 1 2 2.</_>
        <_>12 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 6 6 8 -1.</_>
        <_>14 6 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 2 2 -1.</_>
        <_>11 7 1 1 2.</_>
        <_>12 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 1 3 -1.</_>
        <_>11 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 3 1 -1.</_>
        <_>12 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 1 3 -1.</_>
        <_>11 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 5 9 -1.</_>
        <_>11 13 5 3 3.</_>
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
        <_>11 14 1 3 -1.</_>
        <_>11 15 1 1 3.</_>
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
        <_>11 14 3 3 -1.</_>
        <_>11 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 16 5 4 -1.</_>
        <_>11 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 18 2 2 -1.</_>
        <_>11 18 1 1 2.</_>
        <_>12 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 8 12 -1.</_>
        <_>12 11 8 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 2 3 -1.</_>
        <_>12 7 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 2 2 -1.</_>
        <_>12 9 1 1 2.</_>
        <_>13 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 2 2 -1.</_>
        <_>12 11 1 1 2.</_>
        <_>13 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 8 6 -1.</_>
        <_>16 12 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 8 7 -1.</_>
        <_>16 12 4 7 2.</_>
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
        <_>12 15 2 2 -1.</_>
        <_>12 15 1 1 2.</_>
        <_>13 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 1 8 -1.</_>
        <_>13 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 7 3 13 -1.</_>
        <_>14 7 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 2 4 -1.</_>
        <_>14 11 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 11 4 5 -1.</_>
        <_>15 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 14 3 1 -1.</_>
        <_>14 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 9 -1.</_>
        <_>16 3 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 3 2 -1.</_>
        <_>15 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 4 3 -1.</_>
        <_>17 0 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 4 6 -1.</_>
        <_>15 8 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 0 2 8 -1.</_>
        <_>16 4 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 3 9 -1.</_>
        <_>16 4 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 2 4 12 -1.</_>
        <_>16 2 2 6 2.</_>
        <_>18 8 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 1 4 -1.</_>
        <_>16 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 6 1 10 -1.</_>
        <_>16 11 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 1 2 7 -1.</_>
        <_>18 1 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 3 -1.</_>
        <_>18 2 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 2 5 -1.</_>
        <_>18 2 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 5 3 6 -1.</_>
        <_>17 7 3 2 3.</_>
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
        <_>18 1 2 12 -1.</_>
        <_>18 5 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 1 -1.</_>
        <_>19 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

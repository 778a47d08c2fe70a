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
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-0.9585587382316589</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 156 0.054725825786590576</internalNodes>
          <leafValues>-0.1985720694065094 0.6992337107658386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 -0.01418977975845337</internalNodes>
          <leafValues>0.43886399269104004 -0.43686285614967346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.054455846548080444</internalNodes>
          <leafValues>0.5698012709617615 -0.2045198380947113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.13166218996047974</internalNodes>
          <leafValues>0.5817711353302002 -0.23461465537548065</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.01926840841770172</internalNodes>
          <leafValues>0.571193277835846 -0.256215363740921</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.005500465631484985</internalNodes>
          <leafValues>0.4286758601665497 -0.24009881913661957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 0.16999006271362305</internalNodes>
          <leafValues>0.07065321505069733 -0.9198789596557617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0023471107706427574</internalNodes>
          <leafValues>0.654859185218811 -0.142781600356102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 0.0023777280002832413</internalNodes>
          <leafValues>-0.15685969591140747 0.47217851877212524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.006504900753498077</internalNodes>
          <leafValues>0.4561460018157959 -0.18489970266819</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.005566537380218506</internalNodes>
          <leafValues>0.587505042552948 -0.09720521420240402</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.006054926663637161</internalNodes>
          <leafValues>0.4739917814731598 -0.17439502477645874</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.1218883991241455</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 132 0.08888411521911621</internalNodes>
          <leafValues>-0.13670885562896729 0.66557377576828</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.015705876052379608</internalNodes>
          <leafValues>-0.08961338549852371 0.6298558712005615</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.06529083847999573</internalNodes>
          <leafValues>0.4531126916408539 -0.2590163052082062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.06290197372436523</internalNodes>
          <leafValues>0.260251522064209 -0.32089123129844666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 -0.010054819285869598</internalNodes>
          <leafValues>0.4885968565940857 -0.23023247718811035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.00730181485414505</internalNodes>
          <leafValues>-0.0765150934457779 0.5870258808135986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 -0.0012306813150644302</internalNodes>
          <leafValues>0.44880327582359314 -0.1356251984834671</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.041315943002700806</internalNodes>
          <leafValues>-0.9288641214370728 0.05709252879023552</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.05927532911300659</internalNodes>
          <leafValues>0.5244755148887634 -0.11137577146291733</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 0.3251875638961792</internalNodes>
          <leafValues>0.08153548091650009 -0.8487846255302429</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.003100365400314331</internalNodes>
          <leafValues>0.3192503750324249 -0.18661552667617798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.17777615785598755</internalNodes>
          <leafValues>-0.7623846530914307 0.08696753531694412</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.19690120220184326</internalNodes>
          <leafValues>-0.133259579539299 0.4518405795097351</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.007666107267141342</internalNodes>
          <leafValues>-0.11407476663589478 0.5216768383979797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 -0.004506438970565796</internalNodes>
          <leafValues>0.3817484974861145 -0.12872850894927979</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0395502895116806</internalNodes>
          <leafValues>0.2582539916038513 -0.19553029537200928</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 0.015032991766929626</internalNodes>
          <leafValues>-0.1503429114818573 0.46313658356666565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 0.0044368356466293335</internalNodes>
          <leafValues>-0.10794132202863693 0.387038916349411</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 0.0022185128182172775</internalNodes>
          <leafValues>-0.14405542612075806 0.3153401017189026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.006510991603136063</internalNodes>
          <leafValues>0.07702731341123581 -0.6048072576522827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 -0.0006125764921307564</internalNodes>
          <leafValues>0.36104023456573486 -0.12447947263717651</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.0513654947280884</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 235 -0.17649129033088684</internalNodes>
          <leafValues>0.6338983178138733 -0.11500000208616257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 0.0015590302646160126</internalNodes>
          <leafValues>-0.12131104618310928 0.4005714952945709</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 -0.00817124918103218</internalNodes>
          <leafValues>0.44912615418434143 -0.13996262848377228</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 -0.018619686365127563</internalNodes>
          <leafValues>0.16673199832439423 -0.3309139907360077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 -0.050128236413002014</internalNodes>
          <leafValues>0.277179092168808 -0.2114695906639099</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 -0.021298617124557495</internalNodes>
          <leafValues>0.44024384021759033 -0.11946424841880798</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 0.012130893766880035</internalNodes>
          <leafValues>-0.11226961016654968 0.5125420093536377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.03585365414619446</internalNodes>
          <leafValues>-0.08718291670084 0.524233877658844</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 0.004019543528556824</internalNodes>
          <leafValues>-0.11104608327150345 0.4916031062602997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.029487743973731995</internalNodes>
          <leafValues>-0.11317986249923706 0.44467201828956604</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 -0.009971372783184052</internalNodes>
          <leafValues>0.29883232712745667 -0.17195886373519897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.007640238851308823</internalNodes>
          <leafValues>0.4426426291465759 -0.1142924353480339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.0006092041730880737</internalNodes>
          <leafValues>0.21875043213367462 -0.2231987714767456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.006923496723175049</internalNodes>
          <leafValues>0.09510719776153564 -0.46212881803512573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 -0.00710243359208107</internalNodes>
          <leafValues>0.5315455794334412 -0.09440401196479797</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.10706162452697754</internalNodes>
          <leafValues>-0.777186393737793 0.07534053921699524</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 0.029909327626228333</internalNodes>
          <leafValues>0.031023016199469566 -0.7711047530174255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.0012890426442027092</internalNodes>
          <leafValues>0.3449621796607971 -0.13442373275756836</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 -0.002108469605445862</internalNodes>
          <leafValues>0.27697595953941345 -0.13680025935173035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.05866546928882599</internalNodes>
          <leafValues>0.21270900964736938 -0.2130342572927475</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 -0.02475009858608246</internalNodes>
          <leafValues>0.3409251570701599 -0.15996350347995758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 0.016423016786575317</internalNodes>
          <leafValues>-0.1439117193222046 0.27906981110572815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 -0.04827283322811127</internalNodes>
          <leafValues>0.2853100299835205 -0.14169161021709442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.004847772419452667</internalNodes>
          <leafValues>-0.14206592738628387 0.36778101325035095</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 0.010297104716300964</internalNodes>
          <leafValues>-0.08285737782716751 0.503892183303833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 0.000711396336555481</internalNodes>
          <leafValues>0.1334257423877716 -0.2881578207015991</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.3591245710849762</internalNodes>
          <leafValues>-0.6923103928565979 0.046534132212400436</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 0.03266254812479019</internalNodes>
          <leafValues>0.031615450978279114 -0.7935582399368286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.000761816743761301</internalNodes>
          <leafValues>0.3131731450557709 -0.12034371495246887</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.0011945981532335281</internalNodes>
          <leafValues>-0.11131200194358826 0.3139320909976959</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.0707846879959106</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 92 -0.08419331908226013</internalNodes>
          <leafValues>0.4228486716747284 -0.14713475108146667</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 0.029051899909973145</internalNodes>
          <leafValues>-0.23899653553962708 0.3370620608329773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 0.2058696746826172</internalNodes>
          <leafValues>-0.13555440306663513 0.38060855865478516</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 -0.015476591885089874</internalNodes>
          <leafValues>0.35760393738746643 -0.20687979459762573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 -0.003109622746706009</internalNodes>
          <leafValues>0.3594103157520294 -0.12817232310771942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.05196000635623932</internalNodes>
          <leafValues>0.2815168499946594 -0.19930721819400787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 -0.036637917160987854</internalNodes>
          <leafValues>0.3794577717781067 -0.16893982887268066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 0.010383103042840958</internalNodes>
          <leafValues>-0.05247713625431061 0.5707573890686035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 0.002414122223854065</internalNodes>
          <leafValues>-0.15058715641498566 0.31636688113212585</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.03289801627397537</internalNodes>
          <leafValues>0.0505196712911129 -0.7909422516822815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 0.0035588759928941727</internalNodes>
          <leafValues>-0.09541454911231995 0.4651179909706116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.0050077885389328</internalNodes>
          <leafValues>0.3881755471229553 -0.13426800072193146</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 0.004311021417379379</internalNodes>
          <leafValues>-0.08277703076601028 0.4158308207988739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.02980928122997284</internalNodes>
          <leafValues>-0.520461916923523 0.06530464440584183</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 -0.14511916041374207</internalNodes>
          <leafValues>0.2927888035774231 -0.1718766987323761</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 -0.013422787189483643</internalNodes>
          <leafValues>0.15512394905090332 -0.25892874598503113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 0.002838989719748497</internalNodes>
          <leafValues>-0.08982348442077637 0.35792720317840576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 27 -0.0009283237159252167</internalNodes>
          <leafValues>0.17347300052642822 -0.20153634250164032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 -0.005924370139837265</internalNodes>
          <leafValues>0.3159775137901306 -0.133077934384346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.028015747666358948</internalNodes>
          <leafValues>0.061594799160957336 -0.7188044786453247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.05881328880786896</internalNodes>
          <leafValues>0.03736448287963867 -0.6548942923545837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 0.0007184781134128571</internalNodes>
          <leafValues>-0.15219567716121674 0.2442667931318283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 194 -0.0017587486654520035</internalNodes>
          <leafValues>0.3879226744174957 -0.07949376851320267</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.014821663498878479</internalNodes>
          <leafValues>-0.5907862782478333 0.05360047146677971</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 0.002974648028612137</internalNodes>
          <leafValues>-0.10877744853496552 0.27950790524482727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.007227595895528793</internalNodes>
          <leafValues>-0.067391537129879 0.4407595694065094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.004240021109580994</internalNodes>
          <leafValues>-0.15317386388778687 0.23501649498939514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 0.005658680573105812</internalNodes>
          <leafValues>-0.05639816075563431 0.6127259731292725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.015507139265537262</internalNodes>
          <leafValues>-0.6797019243240356 0.05435559153556824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 0.007154446095228195</internalNodes>
          <leafValues>0.07176782935857773 -0.48438316583633423</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 0.018726855516433716</internalNodes>
          <leafValues>-0.17634469270706177 0.2118346095085144</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 0.02545301616191864</internalNodes>
          <leafValues>0.08771831542253494 -0.4288232624530792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 0.0035843253135681152</internalNodes>
          <leafValues>-0.18049021065235138 0.21348582208156586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.0024476200342178345</internalNodes>
          <leafValues>0.11660656332969666 -0.29969605803489685</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 -0.007482651621103287</internalNodes>
          <leafValues>-0.42528393864631653 0.06538306921720505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.01201283186674118</internalNodes>
          <leafValues>0.22312532365322113 -0.17923665046691895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 0.01266653835773468</internalNodes>
          <leafValues>-0.1349368393421173 0.3004034161567688</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0021394118666648865</internalNodes>
          <leafValues>0.36636796593666077 -0.08797570317983627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 -0.023796267807483673</internalNodes>
          <leafValues>-0.5755371451377869 0.06608499586582184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.0016046082600951195</internalNodes>
          <leafValues>-0.07681246846914291 0.4738943576812744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.00825629010796547</internalNodes>
          <leafValues>0.08298854529857635 -0.44539493322372437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.0011061280965805054</internalNodes>
          <leafValues>0.247087761759758 -0.1271134316921234</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.0379544496536255</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 193 -0.1566038727760315</internalNodes>
          <leafValues>0.4663625955581665 -0.0514950156211853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.005892746150493622</internalNodes>
          <leafValues>-0.12349438667297363 0.3565327525138855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 0.009661130607128143</internalNodes>
          <leafValues>-0.15885168313980103 0.38411810994148254</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.02550068497657776</internalNodes>
          <leafValues>0.173607736825943 -0.2696261703968048</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 0.029102012515068054</internalNodes>
          <leafValues>-0.13349516689777374 0.43848294019699097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.014224328100681305</internalNodes>
          <leafValues>-0.04559006541967392 0.5495333671569824</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.006925009191036224</internalNodes>
          <leafValues>0.3808916211128235 -0.13405105471611023</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 0.04837988317012787</internalNodes>
          <leafValues>-0.1412632316350937 0.30433833599090576</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.24374401569366455</internalNodes>
          <leafValues>0.21861277520656586 -0.21823425590991974</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.01255209743976593</internalNodes>
          <leafValues>0.29617005586624146 -0.20297497510910034</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 0.0015126680955290794</internalNodes>
          <leafValues>-0.07222481071949005 0.4587235748767853</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.0006830068305134773</internalNodes>
          <leafValues>-0.11963855475187302 0.3567602336406708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 0.0009488658979535103</internalNodes>
          <leafValues>-0.14169684052467346 0.31026405096054077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 0.014167070388793945</internalNodes>
          <leafValues>-0.14901408553123474 0.3219330906867981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.014093037694692612</internalNodes>
          <leafValues>-0.5839283466339111 0.06767022609710693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.09871068596839905</internalNodes>
          <leafValues>0.2772909104824066 -0.12553519010543823</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.01614329218864441</internalNodes>
          <leafValues>-0.07270893454551697 0.5816003084182739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 -0.042479753494262695</internalNodes>
          <leafValues>0.1804812103509903 -0.21699759364128113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.12985031306743622</internalNodes>
          <leafValues>-0.5441862940788269 0.08156522363424301</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.008637122809886932</internalNodes>
          <leafValues>-0.0946740135550499 0.3997909426689148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 0.00822540745139122</internalNodes>
          <leafValues>0.08624061942100525 -0.4393993020057678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 0.013113051652908325</internalNodes>
          <leafValues>-0.1912398487329483 0.18534502387046814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.028519079089164734</internalNodes>
          <leafValues>0.1787617802619934 -0.17072483897209167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 -0.004620764404535294</internalNodes>
          <leafValues>0.2862061560153961 -0.139916330575943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.007229110226035118</internalNodes>
          <leafValues>-0.05309893935918808 0.5622411370277405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.011412199586629868</internalNodes>
          <leafValues>0.4987465441226959 -0.05950930714607239</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.017044302076101303</internalNodes>
          <leafValues>0.039985232055187225 -0.8376153111457825</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.0008761477656662464</internalNodes>
          <leafValues>0.32994791865348816 -0.10352493077516556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 0.0034908056259155273</internalNodes>
          <leafValues>-0.08682431280612946 0.33212709426879883</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 0.019382648169994354</internalNodes>
          <leafValues>-0.04744580388069153 0.5655964016914368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.0003126920200884342</internalNodes>
          <leafValues>0.2356991171836853 -0.14794786274433136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 0.03021937608718872</internalNodes>
          <leafValues>0.06902769207954407 -0.45413756370544434</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.005997657775878906</internalNodes>
          <leafValues>0.16907984018325806 -0.16586939990520477</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 -0.0009585767984390259</internalNodes>
          <leafValues>-0.23989930748939514 0.11298883706331253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.002220993861556053</internalNodes>
          <leafValues>0.26738348603248596 -0.10879684239625931</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 -0.0010677380487322807</internalNodes>
          <leafValues>0.3070994019508362 -0.10482073575258255</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 -0.018576309084892273</internalNodes>
          <leafValues>-0.741692841053009 0.043976105749607086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 -0.0014486610889434814</internalNodes>
          <leafValues>0.13031920790672302 -0.23754943907260895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 0.0018570050597190857</internalNodes>
          <leafValues>-0.0960841029882431 0.2859615385532379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 -0.1241651177406311</internalNodes>
          <leafValues>-0.7558361887931824 0.042109131813049316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 -0.06740153580904007</internalNodes>
          <leafValues>-0.767279863357544 0.0294883381575346</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-0.9529044032096863</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 268 -0.24617785215377808</internalNodes>
          <leafValues>0.5140665173530579 -0.046743907034397125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.0015406236052513123</internalNodes>
          <leafValues>0.45731833577156067 -0.07382335513830185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.028613820672035217</internalNodes>
          <leafValues>0.28491052985191345 -0.1211540549993515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 0.012800738215446472</internalNodes>
          <leafValues>0.07623624056577682 -0.4611046314239502</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 -4.7013163566589355e-06</internalNodes>
          <leafValues>0.10706043243408203 -0.2732965052127838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 0.015249073505401611</internalNodes>
          <leafValues>-0.14315864443778992 0.20767426490783691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 0.003743605688214302</internalNodes>
          <leafValues>0.09377529472112656 -0.42182162404060364</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 188 -0.02035423368215561</internalNodes>
          <leafValues>0.3547724485397339 -0.12034794688224792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.03092750906944275</internalNodes>
          <leafValues>0.2814828157424927 -0.11064061522483826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.11160050332546234</internalNodes>
          <leafValues>0.23621141910552979 -0.18861427903175354</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.004374304786324501</internalNodes>
          <leafValues>0.4651679992675781 -0.07198294997215271</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 -0.040144577622413635</internalNodes>
          <leafValues>0.508664608001709 -0.0625951886177063</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.0007399660535156727</internalNodes>
          <leafValues>-0.10721084475517273 0.2810136377811432</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 21 0.006542302668094635</internalNodes>
          <leafValues>0.04392368718981743 -0.5739330053329468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.007703699171543121</internalNodes>
          <leafValues>0.38114356994628906 -0.06236214190721512</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 0.004117451608181</internalNodes>
          <leafValues>-0.13674697279930115 0.24843865633010864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.009482195600867271</internalNodes>
          <leafValues>-0.5996384620666504 0.049192238599061966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.007649596780538559</internalNodes>
          <leafValues>0.3281179666519165 -0.08653715997934341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.10045772790908813</internalNodes>
          <leafValues>-0.12250427901744843 0.228512242436409</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 -0.11353398859500885</internalNodes>
          <leafValues>-0.5731368660926819 0.07626144587993622</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 59 -0.042597293853759766</internalNodes>
          <leafValues>0.33833760023117065 -0.1292368769645691</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 0.06814777851104736</internalNodes>
          <leafValues>0.03853590413928032 -0.7882248759269714</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.11699038743972778</internalNodes>
          <leafValues>0.19950728118419647 -0.13612093031406403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 0.030849292874336243</internalNodes>
          <leafValues>-0.09013247489929199 0.31296131014823914</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.1031024307012558</internalNodes>
          <leafValues>-0.5925958752632141 0.04621928557753563</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.08373820781707764</internalNodes>
          <leafValues>-0.0830499604344368 0.3353444039821625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.0166018009185791</internalNodes>
          <leafValues>0.2194482982158661 -0.11897774040699005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.050739191472530365</internalNodes>
          <leafValues>0.03254853934049606 -0.7025641798973083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.0006414875388145447</internalNodes>
          <leafValues>-0.09687798470258713 0.26099589467048645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 0.009479522705078125</internalNodes>
          <leafValues>0.05282937362790108 -0.4471879005432129</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 -0.0010791569948196411</internalNodes>
          <leafValues>0.14229218661785126 -0.16366001963615417</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.003763817250728607</internalNodes>
          <leafValues>-0.21696513891220093 0.10479529201984406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 -0.0010955105535686016</internalNodes>
          <leafValues>0.3399673104286194 -0.07179317623376846</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 0.0004895366728305817</internalNodes>
          <leafValues>0.09395783394575119 -0.2657882571220398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 -0.0013269595801830292</internalNodes>
          <leafValues>0.2001745104789734 -0.11704181134700775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.002514585852622986</internalNodes>
          <leafValues>0.07286318391561508 -0.34362098574638367</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.0006782962009310722</internalNodes>
          <leafValues>0.20027080178260803 -0.11715174466371536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 -0.001532306894659996</internalNodes>
          <leafValues>-0.19760900735855103 0.12257218360900879</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 -0.024891898036003113</internalNodes>
          <leafValues>-0.559989333152771 0.03995838761329651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.006657056510448456</internalNodes>
          <leafValues>0.2545163035392761 -0.09558362513780594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.005974987521767616</internalNodes>
          <leafValues>-0.053221989423036575 0.4789651930332184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 0.14288732409477234</internalNodes>
          <leafValues>0.06382128596305847 -0.3851223587989807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.004012497141957283</internalNodes>
          <leafValues>-0.05536484718322754 0.4387369155883789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 -0.009974382817745209</internalNodes>
          <leafValues>0.17515520751476288 -0.16398213803768158</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.01537199318408966</internalNodes>
          <leafValues>0.31928208470344543 -0.09871901571750641</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.005579076707363129</internalNodes>
          <leafValues>0.22078801691532135 -0.11451926082372665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 -0.0013703498989343643</internalNodes>
          <leafValues>-0.3667261302471161 0.07829149812459946</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.06280934065580368</internalNodes>
          <leafValues>-0.7438501715660095 0.03251732885837555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 0.00232040137052536</internalNodes>
          <leafValues>-0.10797127336263657 0.22092601656913757</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 -0.043458521366119385</internalNodes>
          <leafValues>0.18021215498447418 -0.140463724732399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 300 0.021114591509103775</internalNodes>
          <leafValues>-0.04313449189066887 0.6335810422897339</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.23989707231521606</internalNodes>
          <leafValues>0.03521953895688057 -0.8902525305747986</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>53</maxWeakCount>
      <stageThreshold>-0.9778968691825867</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 252 -0.16761329770088196</internalNodes>
          <leafValues>0.4471544623374939 -0.09641873091459274</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 -0.037030741572380066</internalNodes>
          <leafValues>0.35422608256340027 -0.10093233734369278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 -0.0018811002373695374</internalNodes>
          <leafValues>-0.29558849334716797 0.12466803938150406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 0.005972195416688919</internalNodes>
          <leafValues>0.08170472085475922 -0.402906596660614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.0014093294739723206</internalNodes>
          <leafValues>0.0973384752869606 -0.33478325605392456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.0053388141095638275</internalNodes>
          <leafValues>-0.31987547874450684 0.10184241086244583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 162 -0.002553410828113556</internalNodes>
          <leafValues>-0.33966541290283203 0.062333934009075165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 0.0007817558944225311</internalNodes>
          <leafValues>-0.07623980194330215 0.38316789269447327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 0.011268913745880127</internalNodes>
          <leafValues>-0.08665379136800766 0.4004511535167694</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.048709169030189514</internalNodes>
          <leafValues>-0.09287386387586594 0.2944134473800659</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.07283732295036316</internalNodes>
          <leafValues>-0.8569365739822388 0.02252734825015068</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.017892085015773773</internalNodes>
          <leafValues>-0.08821455389261246 0.3214876651763916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 0.013142265379428864</internalNodes>
          <leafValues>-0.09112913906574249 0.29460275173187256</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.008679896593093872</internalNodes>
          <leafValues>0.2778928577899933 -0.12198711186647415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 -0.03219103813171387</internalNodes>
          <leafValues>0.21180874109268188 -0.11979253590106964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.07295694947242737</internalNodes>
          <leafValues>-0.12227105349302292 0.33561137318611145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.006009642034769058</internalNodes>
          <leafValues>-0.3635982871055603 0.06727917492389679</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.19947603344917297</internalNodes>
          <leafValues>0.8757059574127197 -0.018350541591644287</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 -0.09114909172058105</internalNodes>
          <leafValues>0.1762024611234665 -0.13114064931869507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 298 -0.00992405042052269</internalNodes>
          <leafValues>0.3318316340446472 -0.08037785440683365</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.016275547444820404</internalNodes>
          <leafValues>0.028826316818594933 -0.8522326946258545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.014425188302993774</internalNodes>
          <leafValues>0.22912441194057465 -0.11895345896482468</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 0.046073198318481445</internalNodes>
          <leafValues>-0.08936041593551636 0.3239459991455078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.004989884793758392</internalNodes>
          <leafValues>0.34514692425727844 -0.06918451189994812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 -0.05573965981602669</internalNodes>
          <leafValues>-0.6216780543327332 0.03763611614704132</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.35252174735069275</internalNodes>
          <leafValues>-0.8996608853340149 0.022518344223499298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 0.0033255070447921753</internalNodes>
          <leafValues>-0.10942241549491882 0.29384252429008484</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 0.002282175701111555</internalNodes>
          <leafValues>0.034961242228746414 -0.7367473840713501</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 0.003452487289905548</internalNodes>
          <leafValues>-0.16044768691062927 0.15148359537124634</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.00032490119338035583</internalNodes>
          <leafValues>-0.11485274881124496 0.1983754187822342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 -0.001759406179189682</internalNodes>
          <leafValues>-0.32114914059638977 0.06544066220521927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 -0.0016877977177500725</internalNodes>
          <leafValues>0.3089587986469269 -0.06885025650262833</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.08169952780008316</internalNodes>
          <leafValues>-0.7772650718688965 0.025793641805648804</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.0010470971465110779</internalNodes>
          <leafValues>-0.22214514017105103 0.09675999730825424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 -0.1580502688884735</internalNodes>
          <leafValues>0.3283875584602356 -0.06933053582906723</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.0011955928057432175</internalNodes>
          <leafValues>-0.06263372302055359 0.3532397449016571</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 -0.0006607295945286751</internalNodes>
          <leafValues>0.2871651351451874 -0.07833057641983032</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 -0.06849737465381622</internalNodes>
          <leafValues>0.22220562398433685 -0.10250778496265411</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.014845862984657288</internalNodes>
          <leafValues>0.24900373816490173 -0.09780246019363403</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 0.003933684900403023</internalNodes>
          <leafValues>-0.066280797123909 0.3480384647846222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.01744900643825531</internalNodes>
          <leafValues>0.2517804503440857 -0.08860789984464645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 0.33577996492385864</internalNodes>
          <leafValues>-0.031148359179496765 0.7815995812416077</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 0.0750332772731781</internalNodes>
          <leafValues>0.04262542352080345 -0.6023666262626648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 0.07079640030860901</internalNodes>
          <leafValues>0.0421195812523365 -0.4850994944572449</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 -0.0006806482560932636</internalNodes>
          <leafValues>0.2419656217098236 -0.0962027981877327</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.006802186369895935</internalNodes>
          <leafValues>0.05197031795978546 -0.46623048186302185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.047231100499629974</internalNodes>
          <leafValues>-0.8349756598472595 0.022219283506274223</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 0.038363970816135406</internalNodes>
          <leafValues>-0.05604206770658493 0.4812606871128082</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 -0.003925036638975143</internalNodes>
          <leafValues>0.28369250893592834 -0.07053679972887039</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 -0.00208846852183342</internalNodes>
          <leafValues>-0.28142455220222473 0.07815073430538177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.031495049595832825</internalNodes>
          <leafValues>0.21991370618343353 -0.10092528909444809</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 0.08947038650512695</internalNodes>
          <leafValues>-0.051035698503255844 0.39672279357910156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.0005972590297460556</internalNodes>
          <leafValues>-0.10007596760988235 0.22765251994132996</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-0.9791151285171509</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 39 -0.06000480800867081</internalNodes>
          <leafValues>0.7133105993270874 0.025401068851351738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 -0.009680617600679398</internalNodes>
          <leafValues>0.40168121457099915 -0.1086011752486229</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 -0.003661409020423889</internalNodes>
          <leafValues>0.2702130079269409 -0.11491362750530243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 0.0092015340924263</internalNodes>
          <leafValues>-0.09457762539386749 0.5079634785652161</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 -0.005120813846588135</internalNodes>
          <leafValues>-0.267772912979126 0.13678091764450073</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 0.009464673697948456</internalNodes>
          <leafValues>0.08535237610340118 -0.33938485383987427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.002210557460784912</internalNodes>
          <leafValues>0.18953554332256317 -0.15895919501781464</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 0.0071106404066085815</internalNodes>
          <leafValues>-0.12042059004306793 0.28726258873939514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 -0.07226289808750153</internalNodes>
          <leafValues>0.21578997373580933 -0.21694348752498627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.02949528396129608</internalNodes>
          <leafValues>0.2882256805896759 -0.08263208717107773</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 -0.018162086606025696</internalNodes>
          <leafValues>0.6125695109367371 -0.07283377647399902</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 0.0064875781536102295</internalNodes>
          <leafValues>-0.08398652076721191 0.31465944647789</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.010396841913461685</internalNodes>
          <leafValues>-0.3127022683620453 0.08477405458688736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 -0.007806558161973953</internalNodes>
          <leafValues>-0.3623363673686981 0.07443409413099289</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.0036585479974746704</internalNodes>
          <leafValues>0.21378590166568756 -0.12672263383865356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 2 -0.0009001493453979492</internalNodes>
          <leafValues>0.11361610144376755 -0.20686225593090057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.030963420867919922</internalNodes>
          <leafValues>0.25428757071495056 -0.09149789810180664</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.0020281393080949783</internalNodes>
          <leafValues>-0.3538752794265747 0.07125430554151535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.0010757483541965485</internalNodes>
          <leafValues>-0.2639159560203552 0.09117889404296875</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 0.002851102501153946</internalNodes>
          <leafValues>-0.13920415937900543 0.1667717695236206</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.029780283570289612</internalNodes>
          <leafValues>-0.08423503488302231 0.29590436816215515</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.010016307234764099</internalNodes>
          <leafValues>-0.11855296790599823 0.21128477156162262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.041036613285541534</internalNodes>
          <leafValues>-0.5968470573425293 0.03589782863855362</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 -0.003161810338497162</internalNodes>
          <leafValues>0.34353309869766235 -0.07344207167625427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 297 0.000821420457214117</internalNodes>
          <leafValues>-0.06845151633024216 0.32149258255958557</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.048642516136169434</internalNodes>
          <leafValues>0.11987078934907913 -0.19115707278251648</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 0.008194327354431152</internalNodes>
          <leafValues>-0.07243333011865616 0.3401775062084198</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.013359695672988892</internalNodes>
          <leafValues>0.1841122806072235 -0.13898123800754547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.0945717990398407</internalNodes>
          <leafValues>0.5554728507995605 -0.059815142303705215</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 0.020107567310333252</internalNodes>
          <leafValues>-0.11583336442708969 0.21810230612754822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.012372627854347229</internalNodes>
          <leafValues>-0.14828947186470032 0.16634443402290344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.0013813283294439316</internalNodes>
          <leafValues>0.07219967246055603 -0.3329784572124481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 0.018701747059822083</internalNodes>
          <leafValues>0.027210783213377 -0.7210898399353027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 -0.00028001703321933746</internalNodes>
          <leafValues>0.14529328048229218 -0.14841316640377045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 -0.0036971978843212128</internalNodes>
          <leafValues>0.22545850276947021 -0.09930923581123352</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 -0.0005272366106510162</internalNodes>
          <leafValues>-0.20468509197235107 0.10940363258123398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.000871710479259491</internalNodes>
          <leafValues>0.21763546764850616 -0.09362390637397766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.008470751345157623</internalNodes>
          <leafValues>-0.06960202753543854 0.313053697347641</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.2838283181190491</internalNodes>
          <leafValues>0.02343948744237423 -0.884116530418396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 0.006987517699599266</internalNodes>
          <leafValues>0.025777842849493027 -0.7128366231918335</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 0.003708931617438793</internalNodes>
          <leafValues>0.03977983817458153 -0.45467668771743774</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 -0.00039291661232709885</internalNodes>
          <leafValues>0.19563184678554535 -0.10326717793941498</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 0.004195298999547958</internalNodes>
          <leafValues>0.02959357760846615 -0.6810702681541443</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.00031356001272797585</internalNodes>
          <leafValues>-0.11318903416395187 0.20582950115203857</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.0008747978135943413</internalNodes>
          <leafValues>-0.06879860907793045 0.2922348380088806</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 0.00929296761751175</internalNodes>
          <leafValues>0.04177100583910942 -0.5469129681587219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.007688567042350769</internalNodes>
          <leafValues>0.2836996614933014 -0.0746740996837616</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 -0.36865848302841187</internalNodes>
          <leafValues>-0.6956354379653931 0.031670454889535904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.0008423179388046265</internalNodes>
          <leafValues>-0.12128095328807831 0.1612909585237503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.04386356845498085</internalNodes>
          <leafValues>-0.6212782859802246 0.03686603903770447</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.010773848742246628</internalNodes>
          <leafValues>-0.4859500825405121 0.03437849134206772</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.004647303372621536</internalNodes>
          <leafValues>-0.2344418466091156 0.07684502750635147</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 0.005882441997528076</internalNodes>
          <leafValues>-0.12980732321739197 0.153455913066864</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 -0.013250783085823059</internalNodes>
          <leafValues>0.2811746299266815 -0.06670282036066055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 0.08421388268470764</internalNodes>
          <leafValues>0.031815897673368454 -0.7697650194168091</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 -0.006307631731033325</internalNodes>
          <leafValues>0.23304733633995056 -0.09207533299922943</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.0013094395399093628</internalNodes>
          <leafValues>0.06889418512582779 -0.37307628989219666</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 0.007310487329959869</internalNodes>
          <leafValues>0.09136290103197098 -0.20860520005226135</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 -0.0003550993278622627</internalNodes>
          <leafValues>-0.20752879977226257 0.10018417239189148</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.0022963741794228554</internalNodes>
          <leafValues>0.40486541390419006 -0.049302831292152405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.00975797325372696</internalNodes>
          <leafValues>-0.2687588334083557 0.08487596362829208</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 96 -0.0012710504233837128</internalNodes>
          <leafValues>0.17772361636161804 -0.12821076810359955</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.0020104125142097473</internalNodes>
          <leafValues>0.2428126186132431 -0.0851404145359993</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 -0.028793513774871826</internalNodes>
          <leafValues>0.23189295828342438 -0.08362823724746704</leafValues>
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
        <_>0 0 2 15 -1.</_>
        <_>1 0 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 19 -1.</_>
        <_>1 0 1 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 6 20 -1.</_>
        <_>0 10 6 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 17 2 -1.</_>
        <_>0 1 17 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 7 18 -1.</_>
        <_>0 7 7 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 20 13 -1.</_>
        <_>10 2 10 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 19 6 -1.</_>
        <_>0 4 19 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 4 11 -1.</_>
        <_>2 3 2 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 6 5 -1.</_>
        <_>3 3 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 3 16 -1.</_>
        <_>0 11 3 8 2.</_>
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
        <_>0 4 14 12 -1.</_>
        <_>0 8 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 9 12 -1.</_>
        <_>3 5 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 6 12 -1.</_>
        <_>0 6 3 6 2.</_>
        <_>3 12 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 12 6 -1.</_>
        <_>6 7 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 8 3 -1.</_>
        <_>0 8 8 1 3.</_>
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
        <_>0 8 7 6 -1.</_>
        <_>0 10 7 2 3.</_>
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
        <_>0 9 16 4 -1.</_>
        <_>8 9 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 4 2 -1.</_>
        <_>2 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 20 4 -1.</_>
        <_>10 16 10 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 10 1 -1.</_>
        <_>5 19 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 2 3 -1.</_>
        <_>2 0 1 3 2.</_>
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
        <_>1 0 2 20 -1.</_>
        <_>2 0 1 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 2 11 -1.</_>
        <_>2 1 1 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 6 1 -1.</_>
        <_>3 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 1 9 17 -1.</_>
        <_>4 1 3 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 4 5 -1.</_>
        <_>3 4 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 8 11 -1.</_>
        <_>5 5 4 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 8 15 -1.</_>
        <_>1 10 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 4 6 -1.</_>
        <_>1 8 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 16 2 -1.</_>
        <_>1 6 8 1 2.</_>
        <_>9 7 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 12 3 -1.</_>
        <_>1 7 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 13 2 -1.</_>
        <_>1 7 13 1 2.</_>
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
        <_>1 7 7 3 -1.</_>
        <_>1 8 7 1 3.</_>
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
        <_>1 7 10 3 -1.</_>
        <_>1 8 10 1 3.</_>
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
        <_>1 9 8 2 -1.</_>
        <_>1 9 4 1 2.</_>
        <_>5 10 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 5 3 -1.</_>
        <_>1 11 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 10 3 -1.</_>
        <_>1 12 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 19 3 -1.</_>
        <_>1 12 19 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 18 3 -1.</_>
        <_>1 14 18 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 4 4 -1.</_>
        <_>2 0 2 2 2.</_>
        <_>4 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 14 14 -1.</_>
        <_>2 0 7 7 2.</_>
        <_>9 7 7 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 18 20 -1.</_>
        <_>11 0 9 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 14 10 -1.</_>
        <_>2 6 14 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 15 10 -1.</_>
        <_>2 6 15 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 4 9 -1.</_>
        <_>2 5 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 18 1 -1.</_>
        <_>11 2 9 1 2.</_>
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
        <_>2 6 8 3 -1.</_>
        <_>2 7 8 1 3.</_>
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
        <_>2 8 1 3 -1.</_>
        <_>2 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 10 10 -1.</_>
        <_>2 9 5 5 2.</_>
        <_>7 14 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 12 10 -1.</_>
        <_>2 9 6 5 2.</_>
        <_>8 14 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 14 2 -1.</_>
        <_>2 9 7 1 2.</_>
        <_>9 10 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 18 3 -1.</_>
        <_>11 9 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 14 10 -1.</_>
        <_>2 15 14 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 18 10 -1.</_>
        <_>2 15 18 5 2.</_>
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
        <_>2 12 16 6 -1.</_>
        <_>2 14 16 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 18 2 -1.</_>
        <_>11 17 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 18 2 2 -1.</_>
        <_>2 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 4 18 -1.</_>
        <_>3 7 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 17 9 -1.</_>
        <_>3 5 17 3 3.</_>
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
        <_>3 5 4 6 -1.</_>
        <_>3 7 4 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 4 15 -1.</_>
        <_>3 10 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 16 11 -1.</_>
        <_>11 5 8 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 6 6 8 -1.</_>
        <_>3 10 6 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 9 12 -1.</_>
        <_>6 7 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 12 8 -1.</_>
        <_>7 7 4 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 14 2 -1.</_>
        <_>3 7 7 1 2.</_>
        <_>10 8 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 10 5 -1.</_>
        <_>8 8 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 14 5 -1.</_>
        <_>10 8 7 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 12 4 -1.</_>
        <_>9 9 6 4 2.</_>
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
        <_>4 0 3 7 -1.</_>
        <_>5 0 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 10 20 -1.</_>
        <_>9 0 5 20 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 8 12 -1.</_>
        <_>4 1 4 6 2.</_>
        <_>8 7 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 1 18 -1.</_>
        <_>4 8 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 13 8 -1.</_>
        <_>4 6 13 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 15 6 -1.</_>
        <_>4 5 15 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 12 2 -1.</_>
        <_>4 5 6 1 2.</_>
        <_>10 6 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 12 3 -1.</_>
        <_>4 6 12 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 6 3 -1.</_>
        <_>4 7 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 1 6 -1.</_>
        <_>4 9 1 2 3.</_>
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
        <_>4 8 8 12 -1.</_>
        <_>4 8 4 6 2.</_>
        <_>8 14 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 16 3 -1.</_>
        <_>12 9 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 1 3 -1.</_>
        <_>4 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 13 9 1 -1.</_>
        <_>7 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 2 2 -1.</_>
        <_>6 0 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 19 -1.</_>
        <_>8 0 3 19 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 6 10 -1.</_>
        <_>5 6 6 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 15 2 -1.</_>
        <_>5 3 15 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 12 13 -1.</_>
        <_>9 3 4 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 4 3 -1.</_>
        <_>7 5 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 6 7 -1.</_>
        <_>7 5 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 3 8 -1.</_>
        <_>5 9 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 12 2 -1.</_>
        <_>5 6 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 2 -1.</_>
        <_>5 7 3 1 2.</_>
        <_>8 8 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 5 3 -1.</_>
        <_>5 8 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 4 -1.</_>
        <_>8 8 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 6 -1.</_>
        <_>5 11 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 2 2 -1.</_>
        <_>6 15 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 17 4 1 -1.</_>
        <_>7 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 17 6 3 -1.</_>
        <_>8 17 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 18 4 2 -1.</_>
        <_>7 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 2 3 -1.</_>
        <_>7 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 4 3 -1.</_>
        <_>8 0 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 9 15 -1.</_>
        <_>9 2 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 8 18 -1.</_>
        <_>6 2 4 9 2.</_>
        <_>10 11 4 9 2.</_>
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
        <_>6 2 11 6 -1.</_>
        <_>6 4 11 2 3.</_>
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
        <_>6 3 9 17 -1.</_>
        <_>9 3 3 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 14 14 -1.</_>
        <_>13 4 7 14 2.</_>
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
        <_>6 5 6 15 -1.</_>
        <_>8 5 2 15 3.</_>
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
        <_>6 6 6 8 -1.</_>
        <_>9 6 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 2 3 -1.</_>
        <_>6 8 2 1 3.</_>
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
        <_>6 7 8 6 -1.</_>
        <_>10 7 4 6 2.</_>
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
        <_>6 10 8 8 -1.</_>
        <_>6 14 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 11 8 -1.</_>
        <_>6 14 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 3 3 -1.</_>
        <_>6 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 13 3 -1.</_>
        <_>6 13 13 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 14 6 -1.</_>
        <_>6 14 14 2 3.</_>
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
        <_>7 1 3 3 -1.</_>
        <_>8 1 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 2 8 8 -1.</_>
        <_>7 6 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 9 7 -1.</_>
        <_>10 4 3 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 2 11 -1.</_>
        <_>8 5 1 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 9 14 -1.</_>
        <_>10 5 3 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 2 -1.</_>
        <_>7 6 3 1 2.</_>
        <_>10 7 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 8 -1.</_>
        <_>7 10 4 4 2.</_>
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
        <_>7 7 4 2 -1.</_>
        <_>7 7 2 1 2.</_>
        <_>9 8 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 1 3 -1.</_>
        <_>7 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 4 -1.</_>
        <_>8 8 1 4 3.</_>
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
        <_>7 8 4 6 -1.</_>
        <_>9 8 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 4 -1.</_>
        <_>10 8 3 4 2.</_>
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
        <_>7 9 2 4 -1.</_>
        <_>7 9 1 2 2.</_>
        <_>8 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 6 4 -1.</_>
        <_>10 9 3 4 2.</_>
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
        <_>7 10 8 4 -1.</_>
        <_>7 12 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 9 8 -1.</_>
        <_>7 14 9 4 2.</_>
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
        <_>7 11 4 4 -1.</_>
        <_>7 11 2 2 2.</_>
        <_>9 13 2 2 2.</_>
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
        <_>7 13 6 2 -1.</_>
        <_>7 13 3 1 2.</_>
        <_>10 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 3 -1.</_>
        <_>9 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 2 5 -1.</_>
        <_>9 0 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 3 9 -1.</_>
        <_>8 3 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 12 -1.</_>
        <_>14 0 6 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 19 -1.</_>
        <_>14 0 6 19 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 9 -1.</_>
        <_>10 2 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 6 14 -1.</_>
        <_>10 2 2 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 12 16 -1.</_>
        <_>12 2 4 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 6 3 -1.</_>
        <_>8 6 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 8 6 -1.</_>
        <_>8 7 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 6 5 -1.</_>
        <_>10 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 7 6 -1.</_>
        <_>8 9 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 8 4 -1.</_>
        <_>8 9 8 2 2.</_>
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
        <_>8 8 3 4 -1.</_>
        <_>9 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 10 6 -1.</_>
        <_>8 8 5 3 2.</_>
        <_>13 11 5 3 2.</_>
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
        <_>8 9 12 6 -1.</_>
        <_>12 9 4 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 2 6 -1.</_>
        <_>8 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 10 9 1 -1.</_>
        <_>11 10 3 1 3.</_>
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
        <_>8 11 12 9 -1.</_>
        <_>8 14 12 3 3.</_>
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
        <_>9 1 8 14 -1.</_>
        <_>9 1 4 7 2.</_>
        <_>13 8 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 4 15 -1.</_>
        <_>11 3 2 15 2.</_>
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
        <_>9 4 5 4 -1.</_>
        <_>9 6 5 2 2.</_>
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
        <_>9 4 8 3 -1.</_>
        <_>9 5 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 10 3 -1.</_>
        <_>9 5 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 10 12 -1.</_>
        <_>9 8 10 4 3.</_>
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
        <_>9 7 2 2 -1.</_>
        <_>9 7 1 1 2.</_>
        <_>10 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 3 2 -1.</_>
        <_>10 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 6 6 -1.</_>
        <_>9 10 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 3 -1.</_>
        <_>10 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 6 4 -1.</_>
        <_>11 8 2 4 3.</_>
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
        <_>9 9 2 2 -1.</_>
        <_>9 9 1 1 2.</_>
        <_>10 10 1 1 2.</_>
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
        <_>9 11 2 6 -1.</_>
        <_>9 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 5 8 -1.</_>
        <_>9 15 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 6 9 -1.</_>
        <_>9 14 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 4 4 -1.</_>
        <_>9 14 4 2 2.</_>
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
        <_>9 13 10 3 -1.</_>
        <_>9 14 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 11 6 -1.</_>
        <_>9 15 11 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 18 4 1 -1.</_>
        <_>11 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 3 13 -1.</_>
        <_>11 2 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 9 15 -1.</_>
        <_>10 7 9 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 4 17 -1.</_>
        <_>12 3 2 17 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 6 6 -1.</_>
        <_>10 5 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 9 6 -1.</_>
        <_>10 5 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 8 15 -1.</_>
        <_>14 4 4 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 10 11 -1.</_>
        <_>15 4 5 11 2.</_>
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
        <_>10 5 8 10 -1.</_>
        <_>14 5 4 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 5 10 15 -1.</_>
        <_>15 5 5 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 3 11 -1.</_>
        <_>11 6 1 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 5 6 -1.</_>
        <_>10 9 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 6 2 -1.</_>
        <_>10 10 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 6 9 -1.</_>
        <_>10 13 6 3 3.</_>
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
        <_>10 11 8 6 -1.</_>
        <_>10 13 8 2 3.</_>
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
        <_>10 13 8 3 -1.</_>
        <_>10 14 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 8 6 -1.</_>
        <_>10 15 8 2 3.</_>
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
        <_>10 14 8 2 -1.</_>
        <_>10 15 8 1 2.</_>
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
        <_>11 2 9 13 -1.</_>
        <_>14 2 3 13 3.</_>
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
        <_>11 4 9 3 -1.</_>
        <_>11 5 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 2 2 -1.</_>
        <_>12 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 6 3 -1.</_>
        <_>11 6 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 7 3 -1.</_>
        <_>11 6 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 6 7 -1.</_>
        <_>13 7 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 3 7 -1.</_>
        <_>12 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 4 4 -1.</_>
        <_>13 8 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 8 3 -1.</_>
        <_>15 9 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 5 4 -1.</_>
        <_>11 11 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 3 3 -1.</_>
        <_>11 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 5 6 -1.</_>
        <_>11 14 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 6 3 -1.</_>
        <_>11 13 6 1 3.</_>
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
        <_>11 13 7 6 -1.</_>
        <_>11 15 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 6 18 -1.</_>
        <_>12 7 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 8 12 -1.</_>
        <_>16 3 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 8 3 -1.</_>
        <_>12 4 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 3 12 -1.</_>
        <_>13 4 1 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 7 3 -1.</_>
        <_>12 5 7 1 3.</_>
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
        <_>12 6 7 6 -1.</_>
        <_>12 8 7 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 6 8 -1.</_>
        <_>14 8 2 8 3.</_>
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
        <_>12 12 7 3 -1.</_>
        <_>12 13 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 6 3 -1.</_>
        <_>12 14 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 17 8 1 -1.</_>
        <_>16 17 4 1 2.</_>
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
        <_>12 19 4 1 -1.</_>
        <_>14 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 2 6 -1.</_>
        <_>13 0 1 3 2.</_>
        <_>14 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 6 17 -1.</_>
        <_>15 0 2 17 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 7 18 -1.</_>
        <_>13 7 7 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 1 3 -1.</_>
        <_>13 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 3 3 -1.</_>
        <_>13 6 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 5 4 2 -1.</_>
        <_>13 6 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 3 10 -1.</_>
        <_>14 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 6 3 8 -1.</_>
        <_>13 10 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 2 10 -1.</_>
        <_>13 8 1 5 2.</_>
        <_>14 13 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 4 3 -1.</_>
        <_>15 8 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 13 2 6 -1.</_>
        <_>13 15 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 6 6 -1.</_>
        <_>14 5 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 5 6 8 -1.</_>
        <_>16 5 2 8 3.</_>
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
        <_>14 7 5 12 -1.</_>
        <_>14 13 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 3 4 -1.</_>
        <_>14 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 13 3 3 -1.</_>
        <_>14 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 14 4 3 -1.</_>
        <_>14 15 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 4 15 -1.</_>
        <_>17 1 2 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 6 4 8 -1.</_>
        <_>17 6 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 7 2 13 -1.</_>
        <_>16 7 1 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 13 3 3 -1.</_>
        <_>15 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 2 10 -1.</_>
        <_>16 1 1 5 2.</_>
        <_>17 6 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 4 5 -1.</_>
        <_>18 9 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 15 4 4 -1.</_>
        <_>18 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 13 -1.</_>
        <_>18 2 1 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 2 3 14 -1.</_>
        <_>17 9 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 1 18 -1.</_>
        <_>18 11 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 9 -1.</_>
        <_>19 6 1 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 6 2 9 -1.</_>
        <_>18 9 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 2 10 -1.</_>
        <_>18 13 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 11 2 2 -1.</_>
        <_>18 11 1 1 2.</_>
        <_>19 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 4 1 9 -1.</_>
        <_>19 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 5 1 9 -1.</_>
        <_>19 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 8 1 8 -1.</_>
        <_>19 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>

<?xml version="1.0"?>
<opencv_storage>
<!-- Haar-AdaBoost cascade written by Surround (surround-train-cascade); load it with cv::CascadeClassifier -->
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>18</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>CORE</mode></featureParams>
  <stageNum>15</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.65448689</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -0.00237208279</internalNodes>
          <leafValues>
            0.539482057 -0.421694189</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -0.0362054408</internalNodes>
          <leafValues>
            0.338757157 -0.434640557</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 0.00660215132</internalNodes>
          <leafValues>
            -0.198310032 0.642347991</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -0.0137183256</internalNodes>
          <leafValues>
            0.514104605 -0.163403198</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -0.010833459</internalNodes>
          <leafValues>
            0.359540612 -0.2292822</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 0.00534411287</internalNodes>
          <leafValues>
            -0.141822547 0.474913746</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -0.00300594838</internalNodes>
          <leafValues>
            0.340781271 -0.178507581</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -0.00154255226</internalNodes>
          <leafValues>
            -0.681828976 0.118218571</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -0.0158491768</internalNodes>
          <leafValues>
            0.425777882 -0.15921627</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -0.0175228044</internalNodes>
          <leafValues>
            0.34986195 -0.170628548</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -0.000622218591</internalNodes>
          <leafValues>
            -0.481427819 0.12997362</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -0.00708233239</internalNodes>
          <leafValues>
            0.296933711 -0.195014656</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -0.0158265419</internalNodes>
          <leafValues>
            0.479368806 -0.099437803</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -0.0108442139</internalNodes>
          <leafValues>
            0.427725613 -0.131683022</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 0.0040828893</internalNodes>
          <leafValues>
            0.168480918 -0.373502493</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 0.000626370776</internalNodes>
          <leafValues>
            0.100493044 -0.471470207</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 0.0164908655</internalNodes>
          <leafValues>
            -0.146855801 0.342312813</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -0.0243905708</internalNodes>
          <leafValues>
            0.324385226 -0.174861491</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -0.0174255483</internalNodes>
          <leafValues>
            0.432018727 -0.0966069028</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -0.00590305775</internalNodes>
          <leafValues>
            0.351636857 -0.150657579</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 0.000381761231</internalNodes>
          <leafValues>
            0.103020273 -0.439325929</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -0.00185488304</internalNodes>
          <leafValues>
            -0.553568423 0.0729353353</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 4.12357986e-05</internalNodes>
          <leafValues>
            -0.235132292 0.185537338</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -0.00209286902</internalNodes>
          <leafValues>
            0.316873223 -0.116337784</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -0.002831575</internalNodes>
          <leafValues>
            0.309455067 -0.134693474</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.5839802</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 -0.00923506171</internalNodes>
          <leafValues>
            0.621460676 -0.292022616</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -0.0051214816</internalNodes>
          <leafValues>
            0.414235443 -0.191939279</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -0.177047104</internalNodes>
          <leafValues>
            0.335478455 -0.261158049</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 0.0170832127</internalNodes>
          <leafValues>
            -0.177668467 0.40878129</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -0.000443247496</internalNodes>
          <leafValues>
            -0.499707907 0.105645575</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -0.00729350932</internalNodes>
          <leafValues>
            0.273549795 -0.186442047</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -0.00900945812</internalNodes>
          <leafValues>
            0.339530706 -0.17109777</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -0.0113783088</internalNodes>
          <leafValues>
            0.433205605 -0.129484579</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -0.0142082982</internalNodes>
          <leafValues>
            0.444206953 -0.109138824</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -0.00224506343</internalNodes>
          <leafValues>
            0.243371189 -0.221838385</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 0.00043315519</internalNodes>
          <leafValues>
            0.118727915 -0.491218954</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -0.00901134126</internalNodes>
          <leafValues>
            0.326120555 -0.142893076</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 0.0528684929</internalNodes>
          <leafValues>
            -0.0696797296 0.5887658</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 0.00124776375</internalNodes>
          <leafValues>
            0.0967262611 -0.486021578</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -0.0208046474</internalNodes>
          <leafValues>
            0.322987258 -0.133896112</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.000440824137</internalNodes>
          <leafValues>
            0.0996392742 -0.464269906</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 0.0124821225</internalNodes>
          <leafValues>
            0.0770314783 -0.440434515</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -0.0189444385</internalNodes>
          <leafValues>
            0.237933904 -0.157572001</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -0.0127617586</internalNodes>
          <leafValues>
            0.303666025 -0.129028738</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -0.0158627667</internalNodes>
          <leafValues>
            0.364777952 -0.0982569829</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -0.00801719539</internalNodes>
          <leafValues>
            0.329328209 -0.131444141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 0.0222356692</internalNodes>
          <leafValues>
            0.106291004 -0.405129045</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -0.0100328121</internalNodes>
          <leafValues>
            0.290454388 -0.132441506</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -0.00439293869</internalNodes>
          <leafValues>
            0.218310982 -0.162119761</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -0.000792621577</internalNodes>
          <leafValues>
            -0.579457998 0.0623182952</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 0.0176056512</internalNodes>
          <leafValues>
            -0.099618867 0.335784018</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -0.0325121582</internalNodes>
          <leafValues>
            0.256683946 -0.136178479</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.07904446</internalNodes>
          <leafValues>
            -0.0531431139 0.656113803</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -0.0210909732</internalNodes>
          <leafValues>
            -0.554825723 0.0712716058</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 0.00795657467</internalNodes>
          <leafValues>
            -0.125513911 0.281953067</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -0.0152615588</internalNodes>
          <leafValues>
            0.333179176 -0.105269849</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -0.0155047029</internalNodes>
          <leafValues>
            0.455526322 -0.0784477219</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -0.00356634939</internalNodes>
          <leafValues>
            0.182333022 -0.163173109</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -0.00110680028</internalNodes>
          <leafValues>
            -0.417018384 0.0727253184</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 0.0812164545</internalNodes>
          <leafValues>
            -0.07141608 0.493451685</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -0.00237466581</internalNodes>
          <leafValues>
            0.311559141 -0.0912863389</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -0.00253460836</internalNodes>
          <leafValues>
            -0.608462572 0.0568358637</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -0.00513173733</internalNodes>
          <leafValues>
            0.173575789 -0.176340178</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -0.00542685064</internalNodes>
          <leafValues>
            0.336657971 -0.0918647796</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -0.00245854724</internalNodes>
          <leafValues>
            0.226536423 -0.133640721</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -0.00455087796</internalNodes>
          <leafValues>
            0.307846844 -0.109405644</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>54</maxWeakCount>
      <stageThreshold>-1.48902845</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 -0.00851668417</internalNodes>
          <leafValues>
            0.45239383 -0.273906648</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -0.0934028327</internalNodes>
          <leafValues>
            0.268092901 -0.270308405</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 0.0105159059</internalNodes>
          <leafValues>
            -0.13568905 0.590006113</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -0.0177325197</internalNodes>
          <leafValues>
            0.382600904 -0.13212347</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -0.0310391225</internalNodes>
          <leafValues>
            0.317816079 -0.138596982</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -0.00073086319</internalNodes>
          <leafValues>
            -0.549885631 0.0787979141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 0.0004385621</internalNodes>
          <leafValues>
            0.11244905 -0.492561936</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -0.00762685109</internalNodes>
          <leafValues>
            0.309482485 -0.145218134</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -0.0112256221</internalNodes>
          <leafValues>
            0.243035823 -0.153968975</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 0.00441829488</internalNodes>
          <leafValues>
            -0.115342803 0.415124387</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 0.0150259342</internalNodes>
          <leafValues>
            -0.0890608728 0.425440341</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 0.0242528357</internalNodes>
          <leafValues>
            0.0766585916 -0.562827408</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -0.000395819778</internalNodes>
          <leafValues>
            -0.347684354 0.109739684</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -0.00339253014</internalNodes>
          <leafValues>
            0.389236391 -0.0962157771</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 3.7119411e-05</internalNodes>
          <leafValues>
            -0.210946172 0.15838705</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -0.00113702216</internalNodes>
          <leafValues>
            -0.439011902 0.0708978996</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 0.00112196023</internalNodes>
          <leafValues>
            0.0788815469 -0.399809629</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -0.00174812414</internalNodes>
          <leafValues>
            0.266128123 -0.134130105</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 0.02529056</internalNodes>
          <leafValues>
            -0.0710434467 0.479620576</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -0.00809556339</internalNodes>
          <leafValues>
            0.261074305 -0.127769545</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -0.01354462</internalNodes>
          <leafValues>
            0.287309766 -0.110404305</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -0.0162351299</internalNodes>
          <leafValues>
            0.319736004 -0.100492738</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -0.0108162686</internalNodes>
          <leafValues>
            0.213579118 -0.129450202</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -0.0132031376</internalNodes>
          <leafValues>
            0.325989932 -0.130306944</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -0.0241330415</internalNodes>
          <leafValues>
            0.150322363 -0.213320702</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -0.0120608173</internalNodes>
          <leafValues>
            0.292629659 -0.098673664</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -0.000230691556</internalNodes>
          <leafValues>
            -0.251784205 0.118633993</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -0.00691420957</internalNodes>
          <leafValues>
            0.305849105 -0.0980582386</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -0.00790948234</internalNodes>
          <leafValues>
            0.195538342 -0.156718612</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -0.0104058841</internalNodes>
          <leafValues>
            0.174357861 -0.159432128</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 0.00236106385</internalNodes>
          <leafValues>
            0.0673619732 -0.402191341</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -0.000420626107</internalNodes>
          <leafValues>
            -0.353154719 0.067968294</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -0.00131713087</internalNodes>
          <leafValues>
            0.229132682 -0.12365213</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -0.00783121586</internalNodes>
          <leafValues>
            0.222158447 -0.11497321</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -0.00355185918</internalNodes>
          <leafValues>
            0.153451368 -0.165523693</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 0.0253071524</internalNodes>
          <leafValues>
            -0.100093201 0.279629558</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 0.0114813652</internalNodes>
          <leafValues>
            -0.0693670288 0.319239497</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -0.00076355855</internalNodes>
          <leafValues>
            -0.297000498 0.0842639655</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -0.00524974382</internalNodes>
          <leafValues>
            0.1990401 -0.125882</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 0.000434470421</internalNodes>
          <leafValues>
            0.102195375 -0.243620858</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 0.0240605883</internalNodes>
          <leafValues>
            -0.076087229 0.405880421</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -0.00106832362</internalNodes>
          <leafValues>
            0.303907126 -0.077268891</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -0.0448445044</internalNodes>
          <leafValues>
            0.27143842 -0.0856274068</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 0.0230667759</internalNodes>
          <leafValues>
            0.062336266 -0.391637504</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 0.00734642614</internalNodes>
          <leafValues>
            -0.0899773315 0.276380032</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -0.00557656167</internalNodes>
          <leafValues>
            -0.473113686 0.0492306426</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -0.00215403223</internalNodes>
          <leafValues>
            0.185793087 -0.117880218</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 0.000368698034</internalNodes>
          <leafValues>
            0.0721495152 -0.327043742</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -0.000470945844</internalNodes>
          <leafValues>
            -0.370175004 0.0733271688</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -0.000773887325</internalNodes>
          <leafValues>
            0.189175278 -0.140589431</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -0.00269871578</internalNodes>
          <leafValues>
            0.227416202 -0.0953319445</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -0.00654190406</internalNodes>
          <leafValues>
            -0.336599857 0.0690064207</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -0.28060773</internalNodes>
          <leafValues>
            0.551351786 -0.0407314748</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -0.0474592447</internalNodes>
          <leafValues>
            0.195485309 -0.107456058</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-1.4987818</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 105 -0.0610121712</internalNodes>
          <leafValues>
            0.420765281 -0.270625949</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -0.00171157904</internalNodes>
          <leafValues>
            0.266097397 -0.213677257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -0.00784287788</internalNodes>
          <leafValues>
            0.166375086 -0.299322248</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 0.00294610066</internalNodes>
          <leafValues>
            -0.193838611 0.245586917</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -0.000986495754</internalNodes>
          <leafValues>
            -0.527026474 0.0886875689</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 0.000722850382</internalNodes>
          <leafValues>
            0.106320441 -0.438526124</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -0.0042627817</internalNodes>
          <leafValues>
            0.280438304 -0.131246686</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -0.00809210725</internalNodes>
          <leafValues>
            0.500714064 -0.0860383064</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 0.000649287365</internalNodes>
          <leafValues>
            0.102196418 -0.337128133</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 0.0203798972</internalNodes>
          <leafValues>
            -0.0777748153 0.362749785</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 0.000564483111</internalNodes>
          <leafValues>
            0.0880854726 -0.317151427</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 0.0159551408</internalNodes>
          <leafValues>
            -0.0823971555 0.385252327</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -0.00588259567</internalNodes>
          <leafValues>
            0.256924659 -0.118715838</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -0.00134413911</internalNodes>
          <leafValues>
            0.179866284 -0.167030767</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -0.000374187133</internalNodes>
          <leafValues>
            -0.377662003 0.0767978057</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -0.00234482018</internalNodes>
          <leafValues>
            0.259296864 -0.113596402</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.000622617197</internalNodes>
          <leafValues>
            0.0556403138 -0.521470845</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -0.0419664681</internalNodes>
          <leafValues>
            0.233870581 -0.119004995</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -0.0109765073</internalNodes>
          <leafValues>
            0.252032012 -0.110314138</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -0.000298877363</internalNodes>
          <leafValues>
            -0.339424551 0.0857771263</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 0.00120140729</internalNodes>
          <leafValues>
            0.109851085 -0.242050514</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.11864376</internalNodes>
          <leafValues>
            -0.0454163402 0.585568964</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -0.0371684358</internalNodes>
          <leafValues>
            0.194416121 -0.138291612</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -0.00275491597</internalNodes>
          <leafValues>
            0.264055341 -0.0895352587</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -0.0103453919</internalNodes>
          <leafValues>
            0.253491133 -0.0989144966</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -0.018223023</internalNodes>
          <leafValues>
            0.424378842 -0.0590062141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 0.141165346</internalNodes>
          <leafValues>
            0.0455874912 -0.549285114</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 0.00294162985</internalNodes>
          <leafValues>
            0.0440140143 -0.452184111</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -0.000752869935</internalNodes>
          <leafValues>
            -0.319034427 0.0635334998</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -0.00321647758</internalNodes>
          <leafValues>
            0.179391578 -0.118018389</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 0.0115848184</internalNodes>
          <leafValues>
            -0.0815301016 0.258100361</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -0.00677277986</internalNodes>
          <leafValues>
            0.173293531 -0.145822182</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 0.000340083614</internalNodes>
          <leafValues>
            0.0999379158 -0.2176186</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 0.0120040979</internalNodes>
          <leafValues>
            -0.0620351955 0.372135431</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -0.0113413297</internalNodes>
          <leafValues>
            0.250120193 -0.0870582908</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 0.0130805522</internalNodes>
          <leafValues>
            -0.0682044625 0.312871456</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 0.000432670407</internalNodes>
          <leafValues>
            0.0872706249 -0.26354745</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 0.0381513387</internalNodes>
          <leafValues>
            0.0564406924 -0.355305433</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -0.00773528917</internalNodes>
          <leafValues>
            0.227093801 -0.0924173966</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 0.010971019</internalNodes>
          <leafValues>
            -0.0932650119 0.245062456</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -0.0630905777</internalNodes>
          <leafValues>
            0.325981021 -0.0710421875</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -0.00222050957</internalNodes>
          <leafValues>
            0.232501417 -0.079082042</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 0.0258911867</internalNodes>
          <leafValues>
            -0.0468901247 0.4297207</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 0.0213407464</internalNodes>
          <leafValues>
            0.0488171577 -0.403781325</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -0.0562659837</internalNodes>
          <leafValues>
            -0.435671896 0.0414091013</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 0.000416784926</internalNodes>
          <leafValues>
            0.0589401461 -0.315363556</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -0.00356436241</internalNodes>
          <leafValues>
            0.206960127 -0.0976273566</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -0.0195117332</internalNodes>
          <leafValues>
            0.321362466 -0.0543590151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -0.0251427162</internalNodes>
          <leafValues>
            0.144788161 -0.129443362</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -0.20284754</internalNodes>
          <leafValues>
            0.207793206 -0.0923708677</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -0.024710523</internalNodes>
          <leafValues>
            -0.295199335 0.0778998211</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -0.00446166005</internalNodes>
          <leafValues>
            0.144919053 -0.126408428</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -0.096941255</internalNodes>
          <leafValues>
            -0.341332257 0.0509751439</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 0.0056548561</internalNodes>
          <leafValues>
            0.0364811122 -0.479354829</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -0.19660908</internalNodes>
          <leafValues>
            0.306336075 -0.0614449494</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 0.00769781508</internalNodes>
          <leafValues>
            -0.0659513101 0.27496624</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -0.00215697242</internalNodes>
          <leafValues>
            0.239800319 -0.0827976614</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -0.0107158795</internalNodes>
          <leafValues>
            0.210738927 -0.0895330682</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 0.0213092491</internalNodes>
          <leafValues>
            -0.0656789839 0.300005257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -0.00369035639</internalNodes>
          <leafValues>
            0.253183961 -0.0650364161</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -0.000690494839</internalNodes>
          <leafValues>
            -0.4030222 0.0467768647</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 0.000967364758</internalNodes>
          <leafValues>
            -0.130451292 0.127693057</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 0.00154098251</internalNodes>
          <leafValues>
            0.0441865996 -0.342612982</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -0.00310679479</internalNodes>
          <leafValues>
            0.192990601 -0.0882927775</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 0.0225374214</internalNodes>
          <leafValues>
            -0.0478566065 0.330794901</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -0.00980496313</internalNodes>
          <leafValues>
            0.238138363 -0.0784814656</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 0.00601098221</internalNodes>
          <leafValues>
            0.0819856003 -0.228071824</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -0.000193362881</internalNodes>
          <leafValues>
            -0.174599424 0.0868471116</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -0.0050208983</internalNodes>
          <leafValues>
            0.146285444 -0.103091061</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -0.0317830592</internalNodes>
          <leafValues>
            0.206265002 -0.0854128674</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -0.000273838668</internalNodes>
          <leafValues>
            0.150981367 -0.109495774</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>87</maxWeakCount>
      <stageThreshold>-1.41133785</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 162 -0.00090780179</internalNodes>
          <leafValues>
            0.250526249 -0.324302942</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -0.0268048216</internalNodes>
          <leafValues>
            0.28886041 -0.167134389</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 0.0213749353</internalNodes>
          <leafValues>
            -0.158714071 0.311785549</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -0.0187729336</internalNodes>
          <leafValues>
            0.271712303 -0.144705936</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -0.176581815</internalNodes>
          <leafValues>
            0.299000382 -0.124308392</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -0.00213120505</internalNodes>
          <leafValues>
            -0.565941274 0.0579388477</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 0.000391015375</internalNodes>
          <leafValues>
            -0.168067381 0.172247827</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 0.00122900307</internalNodes>
          <leafValues>
            0.0584371798 -0.442080617</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -0.00414312072</internalNodes>
          <leafValues>
            0.302833319 -0.101128861</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -0.00076563959</internalNodes>
          <leafValues>
            -0.327782929 0.086887151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 0.000310305506</internalNodes>
          <leafValues>
            0.0732573867 -0.344764203</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -0.00563708972</internalNodes>
          <leafValues>
            0.184195861 -0.151369914</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -0.00960693322</internalNodes>
          <leafValues>
            0.253323615 -0.105520383</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -0.0133131593</internalNodes>
          <leafValues>
            0.250651449 -0.0930219442</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -0.0072019822</internalNodes>
          <leafValues>
            0.18681784 -0.131740779</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 0.0145442206</internalNodes>
          <leafValues>
            0.0611761659 -0.435333282</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 0.00965933036</internalNodes>
          <leafValues>
            -0.0856381506 0.304507792</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 0.00123621779</internalNodes>
          <leafValues>
            0.0723016858 -0.358792841</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -0.000566687784</internalNodes>
          <leafValues>
            -0.312157273 0.0888993368</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -0.00627265032</internalNodes>
          <leafValues>
            0.173007026 -0.125436574</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 0.0114533063</internalNodes>
          <leafValues>
            -0.0733008608 0.3059946</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 4.88492333e-05</internalNodes>
          <leafValues>
            -0.189058453 0.124357373</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -0.0105983838</internalNodes>
          <leafValues>
            0.218821943 -0.100277171</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -0.00685280841</internalNodes>
          <leafValues>
            0.211995408 -0.113571376</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -0.00169152743</internalNodes>
          <leafValues>
            0.197692722 -0.109974198</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 0.0049275388</internalNodes>
          <leafValues>
            0.0803868622 -0.259285569</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -0.00893658213</internalNodes>
          <leafValues>
            0.237707168 -0.0867710859</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 0.142890707</internalNodes>
          <leafValues>
            -0.0282548089 0.662145197</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -0.176061794</internalNodes>
          <leafValues>
            0.235733151 -0.104947038</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -0.00624000747</internalNodes>
          <leafValues>
            0.193684608 -0.101279423</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -0.00894975103</internalNodes>
          <leafValues>
            0.231195614 -0.097547099</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -0.129086167</internalNodes>
          <leafValues>
            -0.471668422 0.042860467</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -0.000707522151</internalNodes>
          <leafValues>
            0.132345945 -0.146557838</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -0.00334991748</internalNodes>
          <leafValues>
            0.206676334 -0.0920597985</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00353942765</internalNodes>
          <leafValues>
            0.289373994 -0.0738677606</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -0.00423803413</internalNodes>
          <leafValues>
            -0.56138587 0.0409878641</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 0.000586211157</internalNodes>
          <leafValues>
            0.0567505397 -0.351151615</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -0.212961376</internalNodes>
          <leafValues>
            0.323111683 -0.0649822429</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -0.0147756711</internalNodes>
          <leafValues>
            0.313287914 -0.0589943826</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -0.00164007675</internalNodes>
          <leafValues>
            0.250714034 -0.0769501701</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -0.00593567267</internalNodes>
          <leafValues>
            0.184873313 -0.0949220434</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 0.0056186514</internalNodes>
          <leafValues>
            -0.0407759547 0.455498457</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -0.00353520969</internalNodes>
          <leafValues>
            0.160289451 -0.105763622</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 0.00185123156</internalNodes>
          <leafValues>
            -0.0775102153 0.243381321</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -0.000554151135</internalNodes>
          <leafValues>
            -0.247983024 0.0790773556</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -0.00611148402</internalNodes>
          <leafValues>
            0.139100805 -0.135595694</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 0.0346480273</internalNodes>
          <leafValues>
            -0.0683901235 0.238671079</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -0.00435826369</internalNodes>
          <leafValues>
            -0.184510812 0.0903602988</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -0.00322499545</internalNodes>
          <leafValues>
            0.163184091 -0.0960757583</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -0.00250240415</internalNodes>
          <leafValues>
            -0.488017231 0.0326263383</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -0.00314061483</internalNodes>
          <leafValues>
            0.151198953 -0.105117656</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -0.00974273589</internalNodes>
          <leafValues>
            0.219991922 -0.0863224939</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 0.00872080494</internalNodes>
          <leafValues>
            0.0977799445 -0.171477884</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -0.00543986075</internalNodes>
          <leafValues>
            0.179809853 -0.103077151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 0.00745449681</internalNodes>
          <leafValues>
            0.0595236495 -0.32694152</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -0.0629362538</internalNodes>
          <leafValues>
            0.426208586 -0.043991711</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -0.01276132</internalNodes>
          <leafValues>
            0.185230419 -0.105278954</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 0.00047030003</internalNodes>
          <leafValues>
            -0.111019611 0.166540384</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 0.000350091519</internalNodes>
          <leafValues>
            0.0733306408 -0.226890728</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -0.000824359944</internalNodes>
          <leafValues>
            0.16957292 -0.0941972882</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 0.000922262319</internalNodes>
          <leafValues>
            0.0713315606 -0.22038345</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -0.0128847165</internalNodes>
          <leafValues>
            -0.249028757 0.0689154416</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -0.0371068791</internalNodes>
          <leafValues>
            -0.446075678 0.0379229635</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -0.0458562635</internalNodes>
          <leafValues>
            0.153483927 -0.0987022966</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 0.021249529</internalNodes>
          <leafValues>
            -0.123153076 0.166705713</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 0.000429706706</internalNodes>
          <leafValues>
            0.0537580289 -0.31185168</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -0.00110895559</internalNodes>
          <leafValues>
            0.15643841 -0.104206689</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 0.237752259</internalNodes>
          <leafValues>
            -0.0246571507 0.612297595</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -0.00789995119</internalNodes>
          <leafValues>
            0.173701659 -0.0879906341</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -0.0152987633</internalNodes>
          <leafValues>
            0.160754621 -0.0999693796</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -0.00269404752</internalNodes>
          <leafValues>
            0.139018834 -0.13062349</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -0.000491621089</internalNodes>
          <leafValues>
            -0.256071985 0.0539943762</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -0.00316535356</internalNodes>
          <leafValues>
            0.173427507 -0.0794785321</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -0.0834075734</internalNodes>
          <leafValues>
            0.511655509 -0.0253481381</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 0.0908473134</internalNodes>
          <leafValues>
            0.0321372263 -0.464169115</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 0.606779635</internalNodes>
          <leafValues>
            -0.0545934513 0.314721644</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -0.0148819797</internalNodes>
          <leafValues>
            0.404587984 -0.036539983</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -0.0255915411</internalNodes>
          <leafValues>
            0.345834225 -0.0391802453</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -0.0128942952</internalNodes>
          <leafValues>
            -0.308679432 0.0469532907</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -0.000189750135</internalNodes>
          <leafValues>
            0.0725554153 -0.177464753</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 0.00791678578</internalNodes>
          <leafValues>
            -0.0583484098 0.277121186</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -0.00238156482</internalNodes>
          <leafValues>
            0.105893351 -0.122656822</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -0.00892342068</internalNodes>
          <leafValues>
            0.153019175 -0.0852854475</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 0.00471466454</internalNodes>
          <leafValues>
            0.0316812657 -0.402073503</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -0.006416074</internalNodes>
          <leafValues>
            0.374900103 -0.0348197669</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 0.00704145944</internalNodes>
          <leafValues>
            0.0351146907 -0.3506414</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -0.00201856461</internalNodes>
          <leafValues>
            0.115160473 -0.108802684</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.4138068</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -0.00456471462</internalNodes>
          <leafValues>
            0.2842049 -0.261946321</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -0.00933837146</internalNodes>
          <leafValues>
            0.26847434 -0.1874924</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -0.00942895003</internalNodes>
          <leafValues>
            0.240984261 -0.166145056</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -0.0038149301</internalNodes>
          <leafValues>
            0.208656207 -0.160898328</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 0.000386069296</internalNodes>
          <leafValues>
            0.0900809541 -0.377150834</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -0.157674417</internalNodes>
          <leafValues>
            0.203063175 -0.155313909</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -0.00214854605</internalNodes>
          <leafValues>
            0.149722412 -0.216959357</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -0.0202651843</internalNodes>
          <leafValues>
            0.263410211 -0.103684016</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -0.00662339898</internalNodes>
          <leafValues>
            0.222076327 -0.106743515</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -0.00876275077</internalNodes>
          <leafValues>
            0.233205527 -0.101908356</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 0.00980408024</internalNodes>
          <leafValues>
            -0.105548657 0.253588319</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -0.000355925644</internalNodes>
          <leafValues>
            -0.349870086 0.0709158629</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -0.00846267119</internalNodes>
          <leafValues>
            0.280685127 -0.0902883932</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -0.00159514265</internalNodes>
          <leafValues>
            -0.518298745 0.0450928137</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 0.00254958984</internalNodes>
          <leafValues>
            -0.100934662 0.254400164</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -0.00243783696</internalNodes>
          <leafValues>
            0.20639275 -0.0967539847</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 0.0204342045</internalNodes>
          <leafValues>
            -0.0508554876 0.387524426</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -0.00143214175</internalNodes>
          <leafValues>
            -0.468923658 0.0513323136</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 0.0343815833</internalNodes>
          <leafValues>
            -0.0892957598 0.242800638</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -0.00491802581</internalNodes>
          <leafValues>
            0.177331477 -0.116497539</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -0.000463221688</internalNodes>
          <leafValues>
            0.0863640159 -0.247265086</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 0.000236694847</internalNodes>
          <leafValues>
            0.0770480037 -0.259172231</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -0.000521729351</internalNodes>
          <leafValues>
            -0.275928617 0.0630389974</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -0.187388152</internalNodes>
          <leafValues>
            -0.470240712 0.0393345803</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 0.00352943037</internalNodes>
          <leafValues>
            0.0349322222 -0.445554286</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -0.00542403478</internalNodes>
          <leafValues>
            0.17527169 -0.105434112</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 0.00782649312</internalNodes>
          <leafValues>
            -0.0833684728 0.297574103</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -0.00323247071</internalNodes>
          <leafValues>
            0.130517095 -0.136241958</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -0.000783971976</internalNodes>
          <leafValues>
            -0.296237588 0.0561905578</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -0.0426754914</internalNodes>
          <leafValues>
            0.228557408 -0.0765087754</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 1.70382446e-05</internalNodes>
          <leafValues>
            -0.145299181 0.114425249</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -0.00284390198</internalNodes>
          <leafValues>
            0.13233529 -0.120168582</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 0.654558659</internalNodes>
          <leafValues>
            -0.0211784672 0.731170356</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 0.0103450408</internalNodes>
          <leafValues>
            -0.0376966894 0.411903024</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -0.00131665822</internalNodes>
          <leafValues>
            0.168524072 -0.114213817</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -0.000468827144</internalNodes>
          <leafValues>
            -0.249227941 0.0651223212</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -0.0101686567</internalNodes>
          <leafValues>
            0.217825711 -0.0751140565</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 0.0174289607</internalNodes>
          <leafValues>
            0.0837641358 -0.19899264</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00277048582</internalNodes>
          <leafValues>
            0.24401474 -0.0811891258</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 0.0889728665</internalNodes>
          <leafValues>
            0.0329109095 -0.560071826</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -0.00900706463</internalNodes>
          <leafValues>
            0.193011716 -0.0822184086</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 0.00700595696</internalNodes>
          <leafValues>
            -0.0783211142 0.213671342</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 0.000428406231</internalNodes>
          <leafValues>
            0.0798764229 -0.211184219</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -0.0134609491</internalNodes>
          <leafValues>
            0.142021641 -0.101145044</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 0.000504822703</internalNodes>
          <leafValues>
            -0.117269471 0.120923288</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -0.180015922</internalNodes>
          <leafValues>
            0.377539754 -0.0449956059</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -0.00033570503</internalNodes>
          <leafValues>
            -0.242899328 0.067243062</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 0.0194171183</internalNodes>
          <leafValues>
            -0.0465179794 0.316178441</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 0.129294038</internalNodes>
          <leafValues>
            -0.0445381813 0.291513652</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -0.0439291783</internalNodes>
          <leafValues>
            0.15691866 -0.100750782</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 0.000109923654</internalNodes>
          <leafValues>
            -0.114925876 0.128235415</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 0.0239536818</internalNodes>
          <leafValues>
            0.0618756115 -0.227002487</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -0.0111343041</internalNodes>
          <leafValues>
            0.179040372 -0.0949677899</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -0.00179943815</internalNodes>
          <leafValues>
            -0.326549649 0.0459027886</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -0.00327317137</internalNodes>
          <leafValues>
            0.15125978 -0.0976774246</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 0.000648370828</internalNodes>
          <leafValues>
            0.0661000311 -0.236958429</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -0.0016812901</internalNodes>
          <leafValues>
            0.131604537 -0.105347343</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 0.000857862062</internalNodes>
          <leafValues>
            0.0933113545 -0.145277053</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -0.00813301094</internalNodes>
          <leafValues>
            0.179858923 -0.0727863833</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -0.0102239661</internalNodes>
          <leafValues>
            0.192264885 -0.0775375292</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -0.0784873515</internalNodes>
          <leafValues>
            -0.530637503 0.0361967385</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 4.22517878e-05</internalNodes>
          <leafValues>
            -0.130939931 0.105519243</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 0.00406383304</internalNodes>
          <leafValues>
            -0.0449505262 0.319099516</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 0.0930741057</internalNodes>
          <leafValues>
            0.0310863853 -0.458037049</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 0.00840948522</internalNodes>
          <leafValues>
            -0.0640112758 0.210343063</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -0.0014278366</internalNodes>
          <leafValues>
            0.116086587 -0.130995646</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.60345935e-05</internalNodes>
          <leafValues>
            0.10467986 -0.122016087</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -0.000463514472</internalNodes>
          <leafValues>
            -0.304087013 0.0456144921</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -0.00400268193</internalNodes>
          <leafValues>
            0.121139757 -0.115292117</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -0.0010467961</internalNodes>
          <leafValues>
            0.210198209 -0.089200303</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 0.00168535439</internalNodes>
          <leafValues>
            -0.0744816363 0.174846485</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -0.00345431222</internalNodes>
          <leafValues>
            0.196756959 -0.0641591921</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 0.00469256612</internalNodes>
          <leafValues>
            0.0400888845 -0.316072464</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -0.00156043633</internalNodes>
          <leafValues>
            -0.209600553 0.0593619123</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.000499442802</internalNodes>
          <leafValues>
            0.0413855948 -0.331782848</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -0.00175393594</internalNodes>
          <leafValues>
            0.10131906 -0.126802832</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -0.00262371125</internalNodes>
          <leafValues>
            0.0949329659 -0.138542652</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -1.99843817e-05</internalNodes>
          <leafValues>
            0.111936212 -0.127230793</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 0.00832360238</internalNodes>
          <leafValues>
            -0.075854443 0.178287506</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -0.012756343</internalNodes>
          <leafValues>
            0.218143761 -0.0705287233</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -0.000645724416</internalNodes>
          <leafValues>
            -0.2496299 0.0598778613</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 0.197001845</internalNodes>
          <leafValues>
            -0.0218930934 0.717236459</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -0.0269690249</internalNodes>
          <leafValues>
            -0.254169226 0.0554971248</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -0.000451595843</internalNodes>
          <leafValues>
            0.0921395123 -0.146931693</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 0.00164232962</internalNodes>
          <leafValues>
            -0.0828735828 0.144957632</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -0.000210190046</internalNodes>
          <leafValues>
            -0.16977784 0.0679234862</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -0.00275285449</internalNodes>
          <leafValues>
            0.131460384 -0.0914962813</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -0.0338090844</internalNodes>
          <leafValues>
            -0.267586172 0.0436223894</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -0.00145149883</internalNodes>
          <leafValues>
            -0.305630565 0.0359322503</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -0.00477355067</internalNodes>
          <leafValues>
            0.13953568 -0.0843725055</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -0.0172935538</internalNodes>
          <leafValues>
            0.14891386 -0.0821025074</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -0.0201540366</internalNodes>
          <leafValues>
            0.0960040465 -0.127550259</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -0.00148619886</internalNodes>
          <leafValues>
            -0.143635184 0.088168703</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -0.222393125</internalNodes>
          <leafValues>
            0.179606855 -0.071353808</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -0.1688115</internalNodes>
          <leafValues>
            -0.554298282 0.0257753786</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -0.0110549182</internalNodes>
          <leafValues>
            0.195893735 -0.0670584887</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -0.0155645423</internalNodes>
          <leafValues>
            0.27258268 -0.0547760725</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -0.0146503486</internalNodes>
          <leafValues>
            -0.376618356 0.034595307</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -0.00272146706</internalNodes>
          <leafValues>
            -0.157478645 0.0809141621</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -0.00134355295</internalNodes>
          <leafValues>
            0.131344542 -0.0975887105</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.41200614</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 300 -0.111889347</internalNodes>
          <leafValues>
            0.460026562 -0.184445173</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -0.000915399869</internalNodes>
          <leafValues>
            0.193511501 -0.227707088</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -0.0270752087</internalNodes>
          <leafValues>
            0.235327706 -0.157642663</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -0.00640544947</internalNodes>
          <leafValues>
            0.205892652 -0.151843801</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -0.049109526</internalNodes>
          <leafValues>
            0.147987023 -0.190801039</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -0.0132924523</internalNodes>
          <leafValues>
            0.187108621 -0.131836534</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -0.00252520223</internalNodes>
          <leafValues>
            0.162546918 -0.154959828</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -0.0138314161</internalNodes>
          <leafValues>
            0.31693697 -0.079332687</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 0.000734046451</internalNodes>
          <leafValues>
            0.0437626019 -0.57790345</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -0.000358383579</internalNodes>
          <leafValues>
            -0.429188281 0.0520870984</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -0.00130388793</internalNodes>
          <leafValues>
            0.11768958 -0.184972107</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 0.00714546395</internalNodes>
          <leafValues>
            0.0446562544 -0.501897991</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -0.0194896348</internalNodes>
          <leafValues>
            0.266320169 -0.0820050836</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -0.0150436722</internalNodes>
          <leafValues>
            0.22769478 -0.0838849172</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 0.00958053488</internalNodes>
          <leafValues>
            -0.0667803809 0.317415357</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -0.000979462755</internalNodes>
          <leafValues>
            -0.385053754 0.058792714</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 0.000314411212</internalNodes>
          <leafValues>
            0.074177742 -0.275510788</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -0.0177608039</internalNodes>
          <leafValues>
            -0.547418058 0.0321178474</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -0.0057852352</internalNodes>
          <leafValues>
            0.137582704 -0.121891275</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 0.174330652</internalNodes>
          <leafValues>
            -0.0332209803 0.614865482</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -0.0106716147</internalNodes>
          <leafValues>
            0.21410282 -0.0788127333</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -0.00147946656</internalNodes>
          <leafValues>
            0.166577905 -0.101063274</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 0.00584581122</internalNodes>
          <leafValues>
            -0.0522243157 0.333412081</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 0.000222527728</internalNodes>
          <leafValues>
            0.0872521698 -0.195405275</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -2.23661737e-05</internalNodes>
          <leafValues>
            0.0817724243 -0.181967109</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 0.751095414</internalNodes>
          <leafValues>
            -0.0203828141 0.795194745</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -0.00199857843</internalNodes>
          <leafValues>
            0.201198086 -0.071628727</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 0.00132216117</internalNodes>
          <leafValues>
            -0.0682322159 0.269214451</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -0.0277325958</internalNodes>
          <leafValues>
            0.137852088 -0.104203992</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -0.0182921123</internalNodes>
          <leafValues>
            0.312088102 -0.0526590943</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -0.000998029485</internalNodes>
          <leafValues>
            0.157916337 -0.0963884965</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -0.0109323394</internalNodes>
          <leafValues>
            0.196052417 -0.069916375</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 0.00109682418</internalNodes>
          <leafValues>
            0.0604594685 -0.285778761</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 0.0829692781</internalNodes>
          <leafValues>
            -0.042682603 0.315542698</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 0.000664715772</internalNodes>
          <leafValues>
            0.0594860055 -0.226567745</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -0.00128215179</internalNodes>
          <leafValues>
            0.136616006 -0.103838362</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -0.0395774543</internalNodes>
          <leafValues>
            0.173123389 -0.0816215798</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -0.0136302318</internalNodes>
          <leafValues>
            0.214710966 -0.0651664063</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -0.000299210136</internalNodes>
          <leafValues>
            0.102937236 -0.130120531</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 0.000242334616</internalNodes>
          <leafValues>
            0.0569091998 -0.248860717</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.6949647e-05</internalNodes>
          <leafValues>
            -0.140779525 0.0952594727</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -0.00713279005</internalNodes>
          <leafValues>
            0.157460481 -0.0886108875</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -0.00613000337</internalNodes>
          <leafValues>
            0.1559228 -0.0952833369</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -0.246630937</internalNodes>
          <leafValues>
            0.385342777 -0.0311377253</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -0.00715402421</internalNodes>
          <leafValues>
            0.181710184 -0.0743411034</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -0.0191343315</internalNodes>
          <leafValues>
            -0.304163843 0.0456682928</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -0.120000869</internalNodes>
          <leafValues>
            0.593112171 -0.0239689853</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -0.00526130246</internalNodes>
          <leafValues>
            -0.221635833 0.0639615655</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 0.00180003676</internalNodes>
          <leafValues>
            -0.0648019388 0.193878859</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -0.00659937039</internalNodes>
          <leafValues>
            0.353964716 -0.0380304083</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 0.000650372996</internalNodes>
          <leafValues>
            0.0624564886 -0.196174264</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -0.00856398419</internalNodes>
          <leafValues>
            0.172212437 -0.0786114186</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -0.00300886342</internalNodes>
          <leafValues>
            0.154183522 -0.092153959</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -0.00819578581</internalNodes>
          <leafValues>
            0.192733139 -0.0681976825</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -0.00182279316</internalNodes>
          <leafValues>
            0.138314709 -0.085458532</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 0.21670568</internalNodes>
          <leafValues>
            -0.0548971854 0.216682449</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 0.000239585745</internalNodes>
          <leafValues>
            0.0564945191 -0.23435393</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -0.270685941</internalNodes>
          <leafValues>
            -0.509628117 0.0215446763</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 0.0256823599</internalNodes>
          <leafValues>
            0.0559380688 -0.213749126</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -0.000589929405</internalNodes>
          <leafValues>
            0.119391046 -0.102194928</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 0.00317323301</internalNodes>
          <leafValues>
            -0.0832219347 0.194707289</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -0.00210549682</internalNodes>
          <leafValues>
            0.124542758 -0.123002306</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 0.00178168667</internalNodes>
          <leafValues>
            -0.118386798 0.110659935</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 0.0257281475</internalNodes>
          <leafValues>
            0.0252024848 -0.566963196</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 0.000226743563</internalNodes>
          <leafValues>
            0.0580168962 -0.216610536</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -0.00128458743</internalNodes>
          <leafValues>
            0.136752233 -0.0899467021</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 0.000305538269</internalNodes>
          <leafValues>
            0.0631727949 -0.208970726</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -0.00758120511</internalNodes>
          <leafValues>
            -0.454351276 0.0273735914</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 0.110599741</internalNodes>
          <leafValues>
            0.024492465 -0.459022403</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -0.0310714357</internalNodes>
          <leafValues>
            -0.119340405 0.0977263674</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -0.00488016009</internalNodes>
          <leafValues>
            0.166619435 -0.0718643963</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -0.00101398188</internalNodes>
          <leafValues>
            0.14721939 -0.0942118689</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -0.00279900525</internalNodes>
          <leafValues>
            -0.621326387 0.0212854128</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -0.00788079854</internalNodes>
          <leafValues>
            0.146637157 -0.0838885978</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -0.00100126211</internalNodes>
          <leafValues>
            0.0902964547 -0.124910288</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 0.00278999005</internalNodes>
          <leafValues>
            0.0577064715 -0.205723166</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 0.00157460663</internalNodes>
          <leafValues>
            -0.0532804765 0.226469964</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -0.00381525932</internalNodes>
          <leafValues>
            0.133392155 -0.110635564</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 0.00118357164</internalNodes>
          <leafValues>
            0.0490505248 -0.230535433</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 0.0253335163</internalNodes>
          <leafValues>
            -0.0715457723 0.170638278</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -0.0168877617</internalNodes>
          <leafValues>
            0.131498262 -0.0911158621</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 0.000618500751</internalNodes>
          <leafValues>
            0.0366034955 -0.297124445</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -0.0937173739</internalNodes>
          <leafValues>
            0.327149957 -0.036388237</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -0.00383829325</internalNodes>
          <leafValues>
            0.230979621 -0.0471175499</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -4.59154835e-05</internalNodes>
          <leafValues>
            0.0962213725 -0.120377026</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -0.251443535</internalNodes>
          <leafValues>
            0.286640674 -0.049207475</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 0.00115424779</internalNodes>
          <leafValues>
            0.0832457244 -0.151198149</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -0.000560422719</internalNodes>
          <leafValues>
            0.0788745582 -0.152043849</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -0.0622407272</internalNodes>
          <leafValues>
            -0.700631917 0.0161455423</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -0.00531639531</internalNodes>
          <leafValues>
            0.136494756 -0.0864793211</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -0.00644112891</internalNodes>
          <leafValues>
            0.167622834 -0.0774663091</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -0.0187923126</internalNodes>
          <leafValues>
            0.134853378 -0.0840118229</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 0.00863205083</internalNodes>
          <leafValues>
            -0.090114072 0.14575015</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -0.0335159302</internalNodes>
          <leafValues>
            0.183500409 -0.0671790242</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 0.00217712717</internalNodes>
          <leafValues>
            0.0576295964 -0.184867665</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 3.62203973e-05</internalNodes>
          <leafValues>
            -0.107550651 0.103748523</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -0.00125691714</internalNodes>
          <leafValues>
            0.128857493 -0.0825953186</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -0.0638582706</internalNodes>
          <leafValues>
            -0.50420326 0.0226176828</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -0.172047511</internalNodes>
          <leafValues>
            -0.466946125 0.0194543004</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -0.00241284166</internalNodes>
          <leafValues>
            0.17352733 -0.060534019</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.40638328</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 374 -0.0631495342</internalNodes>
          <leafValues>
            0.290589958 -0.211506471</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -0.0468370765</internalNodes>
          <leafValues>
            0.299498945 -0.126500994</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -0.00146095036</internalNodes>
          <leafValues>
            0.168963701 -0.180092901</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -0.00568388123</internalNodes>
          <leafValues>
            0.279464722 -0.0942669287</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -0.000248963595</internalNodes>
          <leafValues>
            -0.304959327 0.0835369453</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 0.000187971629</internalNodes>
          <leafValues>
            0.0802868158 -0.282472342</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -0.125912726</internalNodes>
          <leafValues>
            0.276421964 -0.0837556198</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -0.00234809588</internalNodes>
          <leafValues>
            0.156247869 -0.149653688</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -0.00758431014</internalNodes>
          <leafValues>
            0.196410954 -0.0994381085</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 0.0222591497</internalNodes>
          <leafValues>
            0.0604086779 -0.360438049</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -0.00811473653</internalNodes>
          <leafValues>
            0.165888354 -0.110690102</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 0.0127589367</internalNodes>
          <leafValues>
            -0.0665183216 0.296032876</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -0.00125347194</internalNodes>
          <leafValues>
            -0.269137174 0.0643147975</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 0.00301013654</internalNodes>
          <leafValues>
            -0.0601930432 0.291630775</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 0.00253348448</internalNodes>
          <leafValues>
            0.0778703913 -0.211014971</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -0.000501816976</internalNodes>
          <leafValues>
            0.113761887 -0.160307497</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -0.00891670398</internalNodes>
          <leafValues>
            0.180471852 -0.0851132795</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -0.00233911676</internalNodes>
          <leafValues>
            0.208059162 -0.0704019442</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 3.97177282e-05</internalNodes>
          <leafValues>
            -0.150854215 0.0975566953</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 0.00149014499</internalNodes>
          <leafValues>
            0.0443600081 -0.333158731</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 0.0662366748</internalNodes>
          <leafValues>
            0.0315996706 -0.417635739</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 0.00246956944</internalNodes>
          <leafValues>
            0.0543528609 -0.237753808</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -0.00437407568</internalNodes>
          <leafValues>
            0.224510521 -0.054756593</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 0.00817130227</internalNodes>
          <leafValues>
            -0.051211156 0.29478541</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 0.000923815067</internalNodes>
          <leafValues>
            0.0325311348 -0.430243373</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -0.00350077124</internalNodes>
          <leafValues>
            0.155738354 -0.0964243039</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 0.0106515484</internalNodes>
          <leafValues>
            -0.0805745795 0.272243261</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -0.00195768801</internalNodes>
          <leafValues>
            -0.29233098 0.066115424</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -0.00149052264</internalNodes>
          <leafValues>
            -0.190298364 0.0687110573</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -0.00425254926</internalNodes>
          <leafValues>
            0.148358122 -0.0821731687</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -0.0384722203</internalNodes>
          <leafValues>
            0.186291471 -0.0689603686</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -0.00194120628</internalNodes>
          <leafValues>
            0.182205707 -0.0695990771</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -0.00595982093</internalNodes>
          <leafValues>
            0.198759243 -0.0699968562</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -0.0212252699</internalNodes>
          <leafValues>
            0.144386709 -0.0877515227</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 0.0781224817</internalNodes>
          <leafValues>
            0.0120629305 -0.80602771</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 0.0272744745</internalNodes>
          <leafValues>
            0.0464249551 -0.247140065</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -0.0153457019</internalNodes>
          <leafValues>
            0.202163279 -0.0668419749</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -0.0697582662</internalNodes>
          <leafValues>
            -0.427467585 0.0288817827</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 0.00645452086</internalNodes>
          <leafValues>
            -0.0523953475 0.202605903</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -0.00196882198</internalNodes>
          <leafValues>
            0.122809 -0.137709364</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -0.0505603701</internalNodes>
          <leafValues>
            0.153899997 -0.0822949708</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -0.000180094401</internalNodes>
          <leafValues>
            0.0669462904 -0.17997694</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 0.311573863</internalNodes>
          <leafValues>
            -0.0217610095 0.552841544</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 0.0272493921</internalNodes>
          <leafValues>
            -0.0448837802 0.294770718</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -0.051221706</internalNodes>
          <leafValues>
            -0.441394478 0.0273885746</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -0.0182157233</internalNodes>
          <leafValues>
            -0.514390349 0.0189357437</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 0.00244735484</internalNodes>
          <leafValues>
            0.0289698001 -0.358712792</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -0.00403538533</internalNodes>
          <leafValues>
            0.116688915 -0.0908219218</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -0.00563562056</internalNodes>
          <leafValues>
            0.110597953 -0.10609635</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -0.11372143</internalNodes>
          <leafValues>
            0.222542316 -0.0543612912</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -0.00285138329</internalNodes>
          <leafValues>
            -0.214012414 0.0584019981</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -0.00078512833</internalNodes>
          <leafValues>
            0.107083909 -0.123009317</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -0.0614680871</internalNodes>
          <leafValues>
            -0.192959443 0.0683690608</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -0.0027176966</internalNodes>
          <leafValues>
            0.1310969 -0.0966288149</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -0.00753264129</internalNodes>
          <leafValues>
            0.117532343 -0.0867810994</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -0.0797668472</internalNodes>
          <leafValues>
            -0.520099163 0.0189958028</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -0.00103445048</internalNodes>
          <leafValues>
            0.0913514867 -0.107480504</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -0.000472841697</internalNodes>
          <leafValues>
            0.110712692 -0.107482634</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -0.00625692867</internalNodes>
          <leafValues>
            0.136089385 -0.0790323615</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 0.0155823762</internalNodes>
          <leafValues>
            -0.0630810335 0.22703582</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -0.242663324</internalNodes>
          <leafValues>
            0.149791345 -0.0774372369</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -0.00623429706</internalNodes>
          <leafValues>
            -0.217111826 0.0498128124</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -0.00525375269</internalNodes>
          <leafValues>
            0.111737065 -0.0945147052</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 0.0044098245</internalNodes>
          <leafValues>
            -0.0726228133 0.200523317</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 0.00719967112</internalNodes>
          <leafValues>
            0.0331627242 -0.34982729</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -0.000263649214</internalNodes>
          <leafValues>
            0.109999701 -0.135281965</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 0.0129321981</internalNodes>
          <leafValues>
            0.0458630137 -0.267425001</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -0.000396985241</internalNodes>
          <leafValues>
            0.0757902786 -0.138139203</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 0.020217672</internalNodes>
          <leafValues>
            -0.0522680208 0.240799069</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -0.000267799449</internalNodes>
          <leafValues>
            0.103114605 -0.107020795</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -0.00149723527</internalNodes>
          <leafValues>
            0.143775433 -0.0711756647</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -0.000656647491</internalNodes>
          <leafValues>
            -0.331992388 0.0285695177</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -0.00700351084</internalNodes>
          <leafValues>
            0.118324712 -0.0795292184</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 0.0146451201</internalNodes>
          <leafValues>
            -0.0585949495 0.208401486</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -0.0156866312</internalNodes>
          <leafValues>
            -0.353643209 0.0361932218</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -0.0775223002</internalNodes>
          <leafValues>
            -0.711349845 0.0131120076</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 0.0100421673</internalNodes>
          <leafValues>
            -0.0498247147 0.236684039</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -0.0053415955</internalNodes>
          <leafValues>
            0.1366712 -0.114899501</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -0.00386758125</internalNodes>
          <leafValues>
            -0.246424004 0.0408225358</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 0.00438572234</internalNodes>
          <leafValues>
            0.0239135567 -0.426712722</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 0.0121687446</internalNodes>
          <leafValues>
            -0.0421050042 0.241706342</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -0.184560388</internalNodes>
          <leafValues>
            -0.420993894 0.0217346214</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 0.00307336077</internalNodes>
          <leafValues>
            0.0451316647 -0.223758087</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -0.018473668</internalNodes>
          <leafValues>
            0.171604916 -0.0637671128</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -0.00521772541</internalNodes>
          <leafValues>
            0.163529232 -0.0698782951</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 0.00472982135</internalNodes>
          <leafValues>
            -0.0727352798 0.129751593</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -0.00206714729</internalNodes>
          <leafValues>
            -0.526304543 0.0187852159</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -0.0142611219</internalNodes>
          <leafValues>
            0.118835934 -0.0827980414</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -0.000620355248</internalNodes>
          <leafValues>
            -0.135676146 0.0751741827</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 0.0238360241</internalNodes>
          <leafValues>
            -0.039601028 0.251259714</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 0.000751998159</internalNodes>
          <leafValues>
            0.0768732429 -0.142370954</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 0.00376470154</internalNodes>
          <leafValues>
            0.034146525 -0.295897603</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 0.00139449653</internalNodes>
          <leafValues>
            -0.0676563829 0.153340042</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -0.00970649812</internalNodes>
          <leafValues>
            0.251356572 -0.0488308333</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -0.0605568066</internalNodes>
          <leafValues>
            -0.574742794 0.0159545504</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -0.00127686758</internalNodes>
          <leafValues>
            0.0858532935 -0.119513825</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -0.000250460638</internalNodes>
          <leafValues>
            -0.166133523 0.0616292022</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -0.00120099506</internalNodes>
          <leafValues>
            0.174524724 -0.0620814338</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 0.0171182938</internalNodes>
          <leafValues>
            0.0558504425 -0.177158356</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -0.0653109252</internalNodes>
          <leafValues>
            -0.680390298 0.0159472805</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.43844581</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 300 -0.0824186876</internalNodes>
          <leafValues>
            0.285405964 -0.199232534</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -0.04694774</internalNodes>
          <leafValues>
            0.232007265 -0.138543367</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -0.00985947996</internalNodes>
          <leafValues>
            0.210932165 -0.161710769</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -0.00163793913</internalNodes>
          <leafValues>
            0.196336225 -0.148827568</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -0.00830432214</internalNodes>
          <leafValues>
            0.24799633 -0.106165126</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -0.000419761724</internalNodes>
          <leafValues>
            0.0917389914 -0.237907588</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -0.00137140998</internalNodes>
          <leafValues>
            0.217702806 -0.0767493024</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -0.01160229</internalNodes>
          <leafValues>
            0.191649094 -0.11711771</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 0.000348416739</internalNodes>
          <leafValues>
            0.0683283582 -0.315389276</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 0.0112741701</internalNodes>
          <leafValues>
            -0.085031487 0.198325679</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 0.0741241127</internalNodes>
          <leafValues>
            0.0374119617 -0.48320356</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 0.00107278477</internalNodes>
          <leafValues>
            0.0499596857 -0.329947203</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 0.0116326855</internalNodes>
          <leafValues>
            -0.125615343 0.131999493</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -0.00227773283</internalNodes>
          <leafValues>
            0.0997039378 -0.149548158</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -0.125230581</internalNodes>
          <leafValues>
            0.273038894 -0.0654244199</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 0.000384930172</internalNodes>
          <leafValues>
            0.0621512309 -0.255971193</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 0.00365928863</internalNodes>
          <leafValues>
            -0.0815939307 0.191797167</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 0.0245854072</internalNodes>
          <leafValues>
            -0.0699803308 0.20245257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -0.00594814215</internalNodes>
          <leafValues>
            0.109988339 -0.14803499</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -0.000458124618</internalNodes>
          <leafValues>
            -0.303868234 0.0418197028</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -0.00358796539</internalNodes>
          <leafValues>
            0.282800466 -0.0492616743</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 0.0765447617</internalNodes>
          <leafValues>
            0.027318716 -0.516446948</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 0.00533356704</internalNodes>
          <leafValues>
            -0.0365652516 0.35915786</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 0.00375510962</internalNodes>
          <leafValues>
            0.0303776581 -0.468457997</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -0.0104705691</internalNodes>
          <leafValues>
            0.154646873 -0.0735223517</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 0.00589808216</internalNodes>
          <leafValues>
            -0.0790408552 0.218125939</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 0.00163705915</internalNodes>
          <leafValues>
            0.0743939802 -0.192987591</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -0.00563617796</internalNodes>
          <leafValues>
            0.125687957 -0.105383351</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 3.99020864e-05</internalNodes>
          <leafValues>
            -0.115716502 0.0935384259</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 0.0260776319</internalNodes>
          <leafValues>
            0.0305495337 -0.360248715</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 0.0690950751</internalNodes>
          <leafValues>
            -0.0700885877 0.168777183</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00562058762</internalNodes>
          <leafValues>
            0.289092898 -0.0426386334</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 0.0423295721</internalNodes>
          <leafValues>
            0.0481849015 -0.255078822</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 0.000218177825</internalNodes>
          <leafValues>
            0.0572435744 -0.201492384</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -0.00327010965</internalNodes>
          <leafValues>
            -0.25479126 0.0469984859</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -0.0171697885</internalNodes>
          <leafValues>
            0.109916329 -0.104296349</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 0.00757019967</internalNodes>
          <leafValues>
            -0.0515771843 0.33175987</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -0.00202563382</internalNodes>
          <leafValues>
            0.139664024 -0.102807425</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -0.000720284297</internalNodes>
          <leafValues>
            0.11888428 -0.104867287</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -0.000598384766</internalNodes>
          <leafValues>
            0.13408868 -0.0892648548</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -0.00673525874</internalNodes>
          <leafValues>
            0.14043352 -0.0958981141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -0.000424902391</internalNodes>
          <leafValues>
            -0.229532227 0.0531871952</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -0.00145438197</internalNodes>
          <leafValues>
            0.134537175 -0.0881821066</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -0.00141501694</internalNodes>
          <leafValues>
            0.141631544 -0.0872439295</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 0.00337273581</internalNodes>
          <leafValues>
            0.0674498603 -0.180716604</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 0.00786601007</internalNodes>
          <leafValues>
            -0.0520833656 0.202616751</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -3.59157566e-05</internalNodes>
          <leafValues>
            0.104890622 -0.1263441</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -0.0450200178</internalNodes>
          <leafValues>
            0.11898914 -0.10757219</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -0.00104604941</internalNodes>
          <leafValues>
            -0.171352282 0.0656459257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -0.174856946</internalNodes>
          <leafValues>
            0.568636119 -0.0197748709</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -0.000255262537</internalNodes>
          <leafValues>
            0.118053071 -0.103004925</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -0.0113166505</internalNodes>
          <leafValues>
            0.168133855 -0.0715857744</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -0.0165724605</internalNodes>
          <leafValues>
            0.201766193 -0.0574238524</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 0.0276897512</internalNodes>
          <leafValues>
            -0.0601585843 0.273501754</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -0.000588507392</internalNodes>
          <leafValues>
            0.0732634738 -0.146783918</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 0.00561482087</internalNodes>
          <leafValues>
            0.0968335941 -0.13056612</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -0.00223353808</internalNodes>
          <leafValues>
            0.135733321 -0.0800681859</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -0.00631594565</internalNodes>
          <leafValues>
            0.146845356 -0.0789355487</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 0.0224709474</internalNodes>
          <leafValues>
            0.0260465275 -0.4477247</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 0.207129687</internalNodes>
          <leafValues>
            -0.0445654094 0.240384787</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -0.000336201279</internalNodes>
          <leafValues>
            -0.173631296 0.067354694</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -0.0821808726</internalNodes>
          <leafValues>
            0.172400594 -0.0661911517</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -0.112903439</internalNodes>
          <leafValues>
            -0.554813445 0.0214989856</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 0.0409372598</internalNodes>
          <leafValues>
            0.0158668142 -0.56288594</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -0.00759893889</internalNodes>
          <leafValues>
            0.140898973 -0.0745382011</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -0.00775986584</internalNodes>
          <leafValues>
            0.144335508 -0.0822902545</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -0.00457287394</internalNodes>
          <leafValues>
            0.141659245 -0.0888385698</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -0.00560385641</internalNodes>
          <leafValues>
            0.138278291 -0.0800482482</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 0.0209755711</internalNodes>
          <leafValues>
            0.0575797968 -0.211331472</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 0.00408401899</internalNodes>
          <leafValues>
            0.0380818844 -0.290326804</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -0.000800129957</internalNodes>
          <leafValues>
            0.140940666 -0.0801492929</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 0.000776354398</internalNodes>
          <leafValues>
            -0.0809320062 0.23916702</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -0.00527991075</internalNodes>
          <leafValues>
            -0.207886472 0.0535313487</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -0.0444944575</internalNodes>
          <leafValues>
            0.460166633 -0.0248154309</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -0.00955277774</internalNodes>
          <leafValues>
            -0.220136613 0.0495768748</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 0.00344356569</internalNodes>
          <leafValues>
            -0.0638049319 0.166852549</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -0.00154064363</internalNodes>
          <leafValues>
            -0.21928516 0.0498862863</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -0.000593353412</internalNodes>
          <leafValues>
            0.147837237 -0.0815653726</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 0.0762178451</internalNodes>
          <leafValues>
            0.018758744 -0.529847682</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -0.00111413258</internalNodes>
          <leafValues>
            0.104375519 -0.0961055085</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 0.00730292965</internalNodes>
          <leafValues>
            0.0332003124 -0.335993975</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -0.0155918319</internalNodes>
          <leafValues>
            0.184459493 -0.0538021773</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -0.00184154534</internalNodes>
          <leafValues>
            0.100216292 -0.115635231</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -0.000209510297</internalNodes>
          <leafValues>
            -0.200585127 0.0601544157</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -0.0846092105</internalNodes>
          <leafValues>
            -0.800423026 0.0102788294</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 0.00264859363</internalNodes>
          <leafValues>
            -0.0535855517 0.181897178</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -0.00053990318</internalNodes>
          <leafValues>
            -0.208581746 0.0467552505</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -0.0797747225</internalNodes>
          <leafValues>
            0.14061217 -0.0725278854</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -0.00872333348</internalNodes>
          <leafValues>
            0.132062182 -0.0900247693</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 0.107523993</internalNodes>
          <leafValues>
            0.0207477864 -0.478876412</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -0.00152497541</internalNodes>
          <leafValues>
            0.101631917 -0.0951643065</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 0.00234224787</internalNodes>
          <leafValues>
            0.0344907232 -0.265382111</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -0.00590950903</internalNodes>
          <leafValues>
            0.14227204 -0.0708767548</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -0.00431864709</internalNodes>
          <leafValues>
            -0.181603283 0.0545377992</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -0.000536645413</internalNodes>
          <leafValues>
            -0.148876891 0.0680735931</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -0.255836666</internalNodes>
          <leafValues>
            -0.727552593 0.0125703346</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -0.00602530269</internalNodes>
          <leafValues>
            0.109595791 -0.0878518075</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -4.36109258e-05</internalNodes>
          <leafValues>
            0.106093489 -0.117386736</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 0.000575578539</internalNodes>
          <leafValues>
            0.0575588234 -0.182681486</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 0.00959958322</internalNodes>
          <leafValues>
            -0.0617000125 0.176965967</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.44061923</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 507 -0.0627252534</internalNodes>
          <leafValues>
            0.266415685 -0.198925108</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -0.0175966676</internalNodes>
          <leafValues>
            0.201405793 -0.152142748</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -0.0164694153</internalNodes>
          <leafValues>
            0.237455651 -0.112047106</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -0.00330087682</internalNodes>
          <leafValues>
            0.179250926 -0.16679281</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -0.0384254307</internalNodes>
          <leafValues>
            0.256473243 -0.105955526</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 0.00146759814</internalNodes>
          <leafValues>
            -0.154092968 0.165629312</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -0.00282311859</internalNodes>
          <leafValues>
            0.160749853 -0.129564524</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -0.17036812</internalNodes>
          <leafValues>
            0.297885448 -0.0707465783</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -0.000675479241</internalNodes>
          <leafValues>
            -0.294397682 0.0833184868</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 0.00724554434</internalNodes>
          <leafValues>
            -0.0714491606 0.296601176</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -0.00468204822</internalNodes>
          <leafValues>
            0.183306649 -0.099519141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -0.00369156897</internalNodes>
          <leafValues>
            0.187380895 -0.088821657</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -0.000252360827</internalNodes>
          <leafValues>
            0.0798051506 -0.207243696</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -0.0007366598</internalNodes>
          <leafValues>
            -0.299767882 0.0556304753</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 0.0252206717</internalNodes>
          <leafValues>
            0.0683403164 -0.205211908</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 0.000491069106</internalNodes>
          <leafValues>
            0.0571843907 -0.237448528</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -0.0156484246</internalNodes>
          <leafValues>
            0.230930075 -0.0587522313</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -0.00792131387</internalNodes>
          <leafValues>
            0.124352895 -0.114116907</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -0.000506430981</internalNodes>
          <leafValues>
            0.081914559 -0.168066621</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 0.00194661738</internalNodes>
          <leafValues>
            -0.0691121444 0.209894061</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -4.57217393e-05</internalNodes>
          <leafValues>
            0.109565429 -0.140530944</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 0.0111129209</internalNodes>
          <leafValues>
            0.0812354386 -0.191442862</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -0.0151059348</internalNodes>
          <leafValues>
            0.291085482 -0.0482677072</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 0.00198950199</internalNodes>
          <leafValues>
            -0.065758571 0.215861514</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -0.00030614197</internalNodes>
          <leafValues>
            -0.290600181 0.0435490198</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -0.00334915146</internalNodes>
          <leafValues>
            0.204446614 -0.0602354519</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 0.12053068</internalNodes>
          <leafValues>
            0.0253152009 -0.536701918</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -0.00688305218</internalNodes>
          <leafValues>
            0.119751014 -0.100477301</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -0.175838023</internalNodes>
          <leafValues>
            -0.571630478 0.0219495334</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -0.062462721</internalNodes>
          <leafValues>
            -0.24257797 0.0494628251</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -0.00794508122</internalNodes>
          <leafValues>
            -0.367377967 0.0344720669</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -0.00213357643</internalNodes>
          <leafValues>
            -0.196926787 0.0575445704</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -0.00536028296</internalNodes>
          <leafValues>
            0.224510446 -0.0495173223</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -0.000207650242</internalNodes>
          <leafValues>
            -0.170724273 0.0632680953</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -0.00449315878</internalNodes>
          <leafValues>
            0.132161334 -0.0779234394</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00328670954</internalNodes>
          <leafValues>
            0.196896717 -0.0589936785</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 0.00227833167</internalNodes>
          <leafValues>
            0.0887137428 -0.162984163</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -0.00378128234</internalNodes>
          <leafValues>
            0.164420769 -0.0673972294</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -0.00730237039</internalNodes>
          <leafValues>
            0.150236025 -0.0792513862</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -4.17700212e-05</internalNodes>
          <leafValues>
            0.105472833 -0.125030965</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -0.00730809802</internalNodes>
          <leafValues>
            0.171040565 -0.0886004046</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 0.000641512685</internalNodes>
          <leafValues>
            0.0776588693 -0.156766221</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -0.00140912726</internalNodes>
          <leafValues>
            0.131681874 -0.0868541375</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 0.0231429636</internalNodes>
          <leafValues>
            0.0263049398 -0.442141682</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 0.00110541785</internalNodes>
          <leafValues>
            0.0539122932 -0.199156567</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -0.180692896</internalNodes>
          <leafValues>
            -0.430364847 0.0245873667</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 0.00089796778</internalNodes>
          <leafValues>
            0.0375661701 -0.261596143</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -0.013428919</internalNodes>
          <leafValues>
            0.174929366 -0.0649253428</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 0.00370093156</internalNodes>
          <leafValues>
            -0.0726943314 0.186887071</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 0.00818126462</internalNodes>
          <leafValues>
            0.0619177558 -0.193723783</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 0.00570164435</internalNodes>
          <leafValues>
            0.0337753631 -0.301536709</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -0.00113413145</internalNodes>
          <leafValues>
            0.143386632 -0.0701041818</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 0.385402024</internalNodes>
          <leafValues>
            -0.0207087435 0.481642365</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -0.00252659433</internalNodes>
          <leafValues>
            0.112510301 -0.100965321</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -0.0010082532</internalNodes>
          <leafValues>
            0.107841782 -0.10174147</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -0.0285466146</internalNodes>
          <leafValues>
            -0.5811342 0.0186386574</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -0.00423826091</internalNodes>
          <leafValues>
            0.123863019 -0.0828196108</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 0.00948290527</internalNodes>
          <leafValues>
            0.08326222 -0.131444514</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -0.00172199274</internalNodes>
          <leafValues>
            -0.214039579 0.0540701076</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 0.00220320676</internalNodes>
          <leafValues>
            -0.0983239114 0.115169674</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -0.00425963011</internalNodes>
          <leafValues>
            0.135437727 -0.0794802904</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -0.0181714408</internalNodes>
          <leafValues>
            0.240591541 -0.044878304</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -0.0217649247</internalNodes>
          <leafValues>
            0.137995124 -0.0807129145</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 0.785561323</internalNodes>
          <leafValues>
            -0.0518417433 0.212316111</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -0.109825358</internalNodes>
          <leafValues>
            0.635679722 -0.0161995087</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -0.000858789193</internalNodes>
          <leafValues>
            -0.288601309 0.0487949476</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 0.01906332</internalNodes>
          <leafValues>
            0.0516219363 -0.206918687</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -0.000548229786</internalNodes>
          <leafValues>
            0.0885872766 -0.11613553</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -0.00239873305</internalNodes>
          <leafValues>
            0.160973951 -0.0619414784</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -0.304473281</internalNodes>
          <leafValues>
            0.401265055 -0.0250602718</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -0.0226341672</internalNodes>
          <leafValues>
            -0.589842558 0.0188577548</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -6.59212383e-05</internalNodes>
          <leafValues>
            0.0885838121 -0.105389014</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -0.0305940788</internalNodes>
          <leafValues>
            -0.433384955 0.0242011957</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -0.00223346241</internalNodes>
          <leafValues>
            0.120435081 -0.076007314</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 0.00805643015</internalNodes>
          <leafValues>
            -0.0567212254 0.169067681</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -0.00092202262</internalNodes>
          <leafValues>
            0.102659531 -0.123040721</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -0.00244313013</internalNodes>
          <leafValues>
            -0.28049475 0.0328638852</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -0.121092133</internalNodes>
          <leafValues>
            0.538372636 -0.0197273102</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -0.00338854035</internalNodes>
          <leafValues>
            0.0895126909 -0.11251042</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 0.00620112801</internalNodes>
          <leafValues>
            -0.0674520507 0.153527319</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -0.0376577079</internalNodes>
          <leafValues>
            0.109636635 -0.0789506286</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 0.000409293192</internalNodes>
          <leafValues>
            0.0599641614 -0.164282098</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 0.0075922776</internalNodes>
          <leafValues>
            0.0301960744 -0.282517105</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -0.674226642</internalNodes>
          <leafValues>
            -0.766668558 0.013521675</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -0.00112252252</internalNodes>
          <leafValues>
            0.109799586 -0.0816335082</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 0.0016438181</internalNodes>
          <leafValues>
            -0.056268286 0.165291533</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -0.0268338732</internalNodes>
          <leafValues>
            -0.341350138 0.0264390297</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -0.00576006807</internalNodes>
          <leafValues>
            0.134636909 -0.0695901141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 0.0628439188</internalNodes>
          <leafValues>
            0.0489950664 -0.194203809</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -4.05041064e-05</internalNodes>
          <leafValues>
            0.0824684352 -0.113695517</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -0.00396855595</internalNodes>
          <leafValues>
            -0.170152172 0.0547841527</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -0.00391698303</internalNodes>
          <leafValues>
            -0.141034842 0.0664825812</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -0.0139977578</internalNodes>
          <leafValues>
            0.14185524 -0.0703179464</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -0.00593605498</internalNodes>
          <leafValues>
            0.142177165 -0.0782248303</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -0.0159456339</internalNodes>
          <leafValues>
            0.191605583 -0.0606125109</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -0.103908464</internalNodes>
          <leafValues>
            0.406378984 -0.0248482581</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 0.00319463713</internalNodes>
          <leafValues>
            -0.0492446497 0.202425703</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -0.0015482516</internalNodes>
          <leafValues>
            0.122299246 -0.0773647502</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 0.0323046595</internalNodes>
          <leafValues>
            0.0289429631 -0.380258262</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 0.00366035011</internalNodes>
          <leafValues>
            0.0466684252 -0.215517193</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.38077533</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 579 -0.00622030254</internalNodes>
          <leafValues>
            0.475225002 -0.137309253</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -0.00304211653</internalNodes>
          <leafValues>
            0.167546496 -0.199682996</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -0.101713918</internalNodes>
          <leafValues>
            0.84497571 -0.0368380249</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 3.38501923e-05</internalNodes>
          <leafValues>
            -0.206065059 0.126232982</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 0.146888405</internalNodes>
          <leafValues>
            -0.0263796989 0.807207942</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -0.0173924454</internalNodes>
          <leafValues>
            0.274048597 -0.0628422424</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -0.00671882555</internalNodes>
          <leafValues>
            0.156085566 -0.116130859</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 0.027942853</internalNodes>
          <leafValues>
            -0.0712877437 0.266243011</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -0.000390267116</internalNodes>
          <leafValues>
            -0.330415428 0.0591803342</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 0.000304603134</internalNodes>
          <leafValues>
            0.0587900504 -0.295209914</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -0.00864845235</internalNodes>
          <leafValues>
            0.154574528 -0.106874295</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -0.000114012539</internalNodes>
          <leafValues>
            0.0789276063 -0.196429849</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -0.0118665304</internalNodes>
          <leafValues>
            0.189586312 -0.0797630996</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -0.0135648064</internalNodes>
          <leafValues>
            0.171835274 -0.0844128504</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -0.0458921418</internalNodes>
          <leafValues>
            0.153505951 -0.115156643</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -0.00472914847</internalNodes>
          <leafValues>
            0.0619545579 -0.210015312</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -0.00271503581</internalNodes>
          <leafValues>
            0.168483347 -0.0937400535</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -0.0015203103</internalNodes>
          <leafValues>
            -0.688240886 0.0211274885</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00344870053</internalNodes>
          <leafValues>
            0.215343922 -0.0656207725</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -0.00670237653</internalNodes>
          <leafValues>
            0.355910033 -0.036850296</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -0.015696222</internalNodes>
          <leafValues>
            0.185571417 -0.0752883703</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.000179896946</internalNodes>
          <leafValues>
            0.0657897666 -0.222939268</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -0.00563261658</internalNodes>
          <leafValues>
            0.13060157 -0.104741134</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 0.00329558598</internalNodes>
          <leafValues>
            -0.063374199 0.215362221</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -0.00202228082</internalNodes>
          <leafValues>
            0.121332951 -0.11241544</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -0.00040209532</internalNodes>
          <leafValues>
            -0.227119356 0.0527836904</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -0.00341774221</internalNodes>
          <leafValues>
            0.155681506 -0.0831811503</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -0.0574287027</internalNodes>
          <leafValues>
            0.30613336 -0.04372878</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 0.0472522601</internalNodes>
          <leafValues>
            0.0349523835 -0.347668588</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -0.275687277</internalNodes>
          <leafValues>
            -0.434275568 0.0286018513</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -0.00108990818</internalNodes>
          <leafValues>
            -0.264685869 0.0431719869</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -0.00652718451</internalNodes>
          <leafValues>
            0.152677208 -0.0794528946</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -0.0141550424</internalNodes>
          <leafValues>
            -0.416846752 0.0277470499</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -0.000234084204</internalNodes>
          <leafValues>
            0.103374057 -0.104798391</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 0.0103797745</internalNodes>
          <leafValues>
            -0.0684063137 0.230959654</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -0.000351663737</internalNodes>
          <leafValues>
            -0.214558259 0.0545291714</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 0.000446352584</internalNodes>
          <leafValues>
            0.073696658 -0.220817894</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 0.00399264693</internalNodes>
          <leafValues>
            -0.056250535 0.207221672</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -0.00283500063</internalNodes>
          <leafValues>
            0.126254603 -0.0926493481</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 0.000406948937</internalNodes>
          <leafValues>
            0.0575221665 -0.182424083</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 -0.0009648829</internalNodes>
          <leafValues>
            0.112934463 -0.0944546014</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -0.00134807895</internalNodes>
          <leafValues>
            -0.361757249 0.027622072</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -0.166317254</internalNodes>
          <leafValues>
            0.526129365 -0.0223785583</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -0.00491788704</internalNodes>
          <leafValues>
            0.115140326 -0.104934908</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -0.00212908536</internalNodes>
          <leafValues>
            0.1099981 -0.0981472284</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 0.0189994238</internalNodes>
          <leafValues>
            0.0322794057 -0.328893304</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -0.00136674405</internalNodes>
          <leafValues>
            -0.235272273 0.0429816581</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -4.56958078e-05</internalNodes>
          <leafValues>
            0.102209099 -0.110675849</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 0.00858854689</internalNodes>
          <leafValues>
            -0.0568103679 0.18826592</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -0.00366818998</internalNodes>
          <leafValues>
            0.154844254 -0.0926405638</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 0.00115066767</internalNodes>
          <leafValues>
            0.0742667764 -0.141858205</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -0.000527880387</internalNodes>
          <leafValues>
            -0.163652107 0.0621323623</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 0.000643005827</internalNodes>
          <leafValues>
            -0.0750166923 0.135382995</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -0.0106488951</internalNodes>
          <leafValues>
            -0.299718261 0.0375642255</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 0.00563015556</internalNodes>
          <leafValues>
            0.036078658 -0.271879971</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -0.0187977236</internalNodes>
          <leafValues>
            0.136525527 -0.0700352639</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 0.687629282</internalNodes>
          <leafValues>
            -0.0364389345 0.269530892</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 0.156449482</internalNodes>
          <leafValues>
            0.0151728755 -0.638164759</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -0.00371393422</internalNodes>
          <leafValues>
            0.120466426 -0.0805533603</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 -0.00401944248</internalNodes>
          <leafValues>
            0.141368136 -0.0940018073</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -0.00311465748</internalNodes>
          <leafValues>
            -0.167398468 0.0616007</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -0.00760359736</internalNodes>
          <leafValues>
            0.107801467 -0.0913817286</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -0.00916410796</internalNodes>
          <leafValues>
            0.163944483 -0.0666874051</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -7.03915721e-05</internalNodes>
          <leafValues>
            0.0713615268 -0.154707238</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -0.0193939488</internalNodes>
          <leafValues>
            -0.177760616 0.0550984628</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 0.221199408</internalNodes>
          <leafValues>
            -0.0568468906 0.215895012</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -0.00778800622</internalNodes>
          <leafValues>
            0.119567029 -0.0926348194</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 0.0389873311</internalNodes>
          <leafValues>
            0.0366091095 -0.29204452</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 0.00868819654</internalNodes>
          <leafValues>
            -0.056730777 0.19971557</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -0.00361357955</internalNodes>
          <leafValues>
            -0.178649873 0.0643657893</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -0.198791146</internalNodes>
          <leafValues>
            0.267874211 -0.0400208905</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -2.90520347e-05</internalNodes>
          <leafValues>
            0.093136631 -0.122210555</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -0.00200764975</internalNodes>
          <leafValues>
            0.168167889 -0.0680397078</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 0.00185468048</internalNodes>
          <leafValues>
            -0.0838490576 0.224091232</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 0.00102812937</internalNodes>
          <leafValues>
            0.0654834136 -0.174719051</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -0.00608463399</internalNodes>
          <leafValues>
            0.142940223 -0.0751030296</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 0.0103124008</internalNodes>
          <leafValues>
            -0.0731300786 0.197360694</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -0.108203426</internalNodes>
          <leafValues>
            0.713344276 -0.0113311922</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -0.00777692162</internalNodes>
          <leafValues>
            -0.150012195 0.0648529902</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -0.00449796719</internalNodes>
          <leafValues>
            0.125095621 -0.0812750012</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -0.00822370499</internalNodes>
          <leafValues>
            0.147103608 -0.0636780187</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -0.00162474741</internalNodes>
          <leafValues>
            0.127891093 -0.0691310912</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -0.0794315189</internalNodes>
          <leafValues>
            -0.72682631 0.0121452771</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 0.00959664769</internalNodes>
          <leafValues>
            0.0183132719 -0.452613562</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -0.2745215</internalNodes>
          <leafValues>
            -0.656734407 0.0139611019</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -0.0398279056</internalNodes>
          <leafValues>
            -0.449476659 0.0182846636</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -0.000721466378</internalNodes>
          <leafValues>
            0.133432299 -0.0637925193</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -0.00292104692</internalNodes>
          <leafValues>
            -0.262565881 0.0326147899</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -0.00363557576</internalNodes>
          <leafValues>
            0.0975963399 -0.0947783366</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 0.000171855238</internalNodes>
          <leafValues>
            -0.0901730955 0.0992492586</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 0.0947116911</internalNodes>
          <leafValues>
            0.0221126676 -0.444574744</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -0.00182482926</internalNodes>
          <leafValues>
            0.102653988 -0.0899573341</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 0.000471825537</internalNodes>
          <leafValues>
            0.0316751748 -0.266725987</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -0.000931081478</internalNodes>
          <leafValues>
            -0.230120063 0.0377327539</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -0.00160806731</internalNodes>
          <leafValues>
            0.100327946 -0.0884002373</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -0.0016369872</internalNodes>
          <leafValues>
            0.12647815 -0.0687098652</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -0.0222786982</internalNodes>
          <leafValues>
            0.173455238 -0.0526609942</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -0.0453559086</internalNodes>
          <leafValues>
            -0.509049177 0.0190863218</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 0.0124418186</internalNodes>
          <leafValues>
            0.00831611175 -0.920256615</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 0.119629234</internalNodes>
          <leafValues>
            0.0134514691 -0.556910396</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.3333782</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 632 -0.0937427878</internalNodes>
          <leafValues>
            0.394294977 -0.146910638</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -0.000590224634</internalNodes>
          <leafValues>
            0.145155415 -0.192860842</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 0.00830798317</internalNodes>
          <leafValues>
            -0.0578728877 0.499000192</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 0.137451053</internalNodes>
          <leafValues>
            -0.0471640006 0.361258864</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 0.000304367219</internalNodes>
          <leafValues>
            -0.155921027 0.154707938</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 0.0213618036</internalNodes>
          <leafValues>
            -0.0706526265 0.251663446</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -0.0329539292</internalNodes>
          <leafValues>
            0.509392858 -0.0326659568</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -0.000726531143</internalNodes>
          <leafValues>
            -0.280029774 0.0566410981</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -0.0032273985</internalNodes>
          <leafValues>
            0.142860681 -0.104115166</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 0.000423992838</internalNodes>
          <leafValues>
            0.0639162138 -0.200272202</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 0.792316437</internalNodes>
          <leafValues>
            -0.0246605892 0.747304797</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -0.0181880854</internalNodes>
          <leafValues>
            0.316754192 -0.0383070707</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -0.00592208467</internalNodes>
          <leafValues>
            0.252839714 -0.0489000045</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 0.00113256625</internalNodes>
          <leafValues>
            0.0309421681 -0.483932972</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -0.00122263306</internalNodes>
          <leafValues>
            0.113505729 -0.117165796</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 0.000201293951</internalNodes>
          <leafValues>
            0.0636389256 -0.240677714</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -0.00288356189</internalNodes>
          <leafValues>
            0.166921586 -0.0849666148</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 -0.000718618801</internalNodes>
          <leafValues>
            0.0834295601 -0.187151611</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -0.00172183709</internalNodes>
          <leafValues>
            -0.227770671 0.0540299378</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 0.0048331283</internalNodes>
          <leafValues>
            -0.0697531626 0.1962571</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -0.00612645736</internalNodes>
          <leafValues>
            0.0770841539 -0.189788505</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 0.000648003886</internalNodes>
          <leafValues>
            -0.0613396689 0.203710973</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 0.0473721474</internalNodes>
          <leafValues>
            0.0318611264 -0.360428274</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -0.101402134</internalNodes>
          <leafValues>
            -0.314079821 0.0392872915</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 0.00768634398</internalNodes>
          <leafValues>
            0.0242366195 -0.387752593</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -0.00158016407</internalNodes>
          <leafValues>
            0.146187216 -0.0695305765</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 0.00958526134</internalNodes>
          <leafValues>
            0.022386305 -0.460153997</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 0.0140502118</internalNodes>
          <leafValues>
            -0.0471094474 0.214689836</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 0.000197103858</internalNodes>
          <leafValues>
            0.0579118133 -0.18631205</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -0.000168088649</internalNodes>
          <leafValues>
            -0.213505492 0.0636648759</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -0.00199336233</internalNodes>
          <leafValues>
            0.114926226 -0.0950428098</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 0.00102292281</internalNodes>
          <leafValues>
            -0.0739662126 0.209775031</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -0.0111910347</internalNodes>
          <leafValues>
            0.136804923 -0.0715367869</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -0.00938621815</internalNodes>
          <leafValues>
            -0.26595822 0.0439321138</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 0.0302886404</internalNodes>
          <leafValues>
            -0.0383007936 0.266969204</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -0.00033438229</internalNodes>
          <leafValues>
            0.0655239522 -0.17469421</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -0.0446039848</internalNodes>
          <leafValues>
            0.142853409 -0.0768115744</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -0.00635181926</internalNodes>
          <leafValues>
            0.138041705 -0.0779965445</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -0.0481483042</internalNodes>
          <leafValues>
            -0.6425488 0.0169467218</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -0.00357115618</internalNodes>
          <leafValues>
            0.275692195 -0.0373884737</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 0.0547376275</internalNodes>
          <leafValues>
            -0.0431767665 0.222437784</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -0.00217082584</internalNodes>
          <leafValues>
            0.112779766 -0.104071461</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -0.0809597075</internalNodes>
          <leafValues>
            0.640632093 -0.0158540644</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 0.688917637</internalNodes>
          <leafValues>
            -0.018893715 0.476820886</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -0.105269909</internalNodes>
          <leafValues>
            -0.361058652 0.0267660208</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -0.000901944004</internalNodes>
          <leafValues>
            0.13071467 -0.0716491789</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 0.0174059346</internalNodes>
          <leafValues>
            0.0152921006 -0.559486091</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 0.0103950296</internalNodes>
          <leafValues>
            -0.0455272458 0.246937796</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -0.00192061672</internalNodes>
          <leafValues>
            0.146417558 -0.0655594319</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.000859158463</internalNodes>
          <leafValues>
            0.0224869177 -0.420208752</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 0.00646346249</internalNodes>
          <leafValues>
            0.0369651727 -0.229176491</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -0.00146660674</internalNodes>
          <leafValues>
            0.151228979 -0.0648627579</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -0.00606888393</internalNodes>
          <leafValues>
            0.14783375 -0.0614623763</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 0.0223018639</internalNodes>
          <leafValues>
            -0.0453239381 0.212389559</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -0.00633161189</internalNodes>
          <leafValues>
            0.149115995 -0.0753790066</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 0.000583020272</internalNodes>
          <leafValues>
            0.0618791841 -0.142114684</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 0.0010773153</internalNodes>
          <leafValues>
            -0.0970078856 0.110410348</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -0.0172193497</internalNodes>
          <leafValues>
            0.133669868 -0.0812052116</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -0.000255001534</internalNodes>
          <leafValues>
            0.076889731 -0.12590605</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -0.00703597115</internalNodes>
          <leafValues>
            0.147377446 -0.0670858249</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 0.0222590566</internalNodes>
          <leafValues>
            -0.0355480313 0.294211149</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 0.0424171612</internalNodes>
          <leafValues>
            0.031368807 -0.331104606</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -6.08113623e-05</internalNodes>
          <leafValues>
            0.0640426874 -0.141519651</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -0.00433527306</internalNodes>
          <leafValues>
            0.113830894 -0.086778596</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -0.00720194448</internalNodes>
          <leafValues>
            0.117920429 -0.0789476484</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -0.0210441388</internalNodes>
          <leafValues>
            -0.354741782 0.0255847331</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -0.0165163949</internalNodes>
          <leafValues>
            0.234541401 -0.0429809876</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -0.0156113692</internalNodes>
          <leafValues>
            -0.374594957 0.0245809257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 0.000403657847</internalNodes>
          <leafValues>
            0.051512327 -0.177121252</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 0.010420667</internalNodes>
          <leafValues>
            -0.0154402042 0.586356699</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -0.00502838194</internalNodes>
          <leafValues>
            -0.465379417 0.0218991805</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -0.00561532378</internalNodes>
          <leafValues>
            -0.228510112 0.0358595178</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 0.00369353034</internalNodes>
          <leafValues>
            -0.0457163863 0.19009088</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -0.00113951298</internalNodes>
          <leafValues>
            0.142785639 -0.0676369518</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 0.234234065</internalNodes>
          <leafValues>
            -0.0359448865 0.258703083</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 0.0943366587</internalNodes>
          <leafValues>
            0.037626192 -0.288485378</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 0.000282527762</internalNodes>
          <leafValues>
            -0.106815569 0.0921981484</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 0.00243274588</internalNodes>
          <leafValues>
            0.0765329301 -0.123713389</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -0.0236583427</internalNodes>
          <leafValues>
            0.259572685 -0.0326790735</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -0.00112527399</internalNodes>
          <leafValues>
            0.106348172 -0.0917861909</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -0.000198185357</internalNodes>
          <leafValues>
            0.0889079869 -0.110838644</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 0.0108127631</internalNodes>
          <leafValues>
            -0.0198528636 0.525503874</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -0.000449323852</internalNodes>
          <leafValues>
            -0.195976928 0.0501740128</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -0.0325731859</internalNodes>
          <leafValues>
            -0.718865991 0.012767178</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 0.00882555358</internalNodes>
          <leafValues>
            -0.0705505759 0.126355141</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -4.6063542e-05</internalNodes>
          <leafValues>
            0.0804646984 -0.128942519</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 0.0101786815</internalNodes>
          <leafValues>
            -0.0563678183 0.194784611</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 0.018907249</internalNodes>
          <leafValues>
            0.0509626903 -0.19776468</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -0.162761003</internalNodes>
          <leafValues>
            0.737362444 -0.0113031464</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -0.00166281429</internalNodes>
          <leafValues>
            0.127039269 -0.0669629648</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -0.00210071122</internalNodes>
          <leafValues>
            0.0798654333 -0.10823945</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -0.000334744225</internalNodes>
          <leafValues>
            -0.201315984 0.0462060273</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -0.000221908063</internalNodes>
          <leafValues>
            0.0963409021 -0.102401681</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -0.00230454234</internalNodes>
          <leafValues>
            -0.207135543 0.0445136055</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -0.00198666635</internalNodes>
          <leafValues>
            0.141847327 -0.0615116172</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -0.0307310186</internalNodes>
          <leafValues>
            -0.506935418 0.0171341058</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 0.0547475219</internalNodes>
          <leafValues>
            -0.0193041693 0.487327099</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 0.0429888293</internalNodes>
          <leafValues>
            0.0198466722 -0.502351224</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -0.000882723485</internalNodes>
          <leafValues>
            0.098890394 -0.0857558101</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 0.000329566799</internalNodes>
          <leafValues>
            0.0479323678 -0.193110749</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.3284483</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 105 -0.0771034807</internalNodes>
          <leafValues>
            0.243959367 -0.19164969</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -0.0660212412</internalNodes>
          <leafValues>
            0.211323366 -0.12590149</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.78183545e-05</internalNodes>
          <leafValues>
            0.122617058 -0.176655605</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -0.0203199014</internalNodes>
          <leafValues>
            0.192177311 -0.095870629</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -0.000583504036</internalNodes>
          <leafValues>
            0.104434386 -0.17494151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -0.0328947976</internalNodes>
          <leafValues>
            0.391352057 -0.0451453477</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -0.00228806818</internalNodes>
          <leafValues>
            0.134425491 -0.149770901</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -0.000461317337</internalNodes>
          <leafValues>
            -0.23035574 0.0579197146</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 0.00051848439</internalNodes>
          <leafValues>
            0.0559876263 -0.277867854</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 0.0179313347</internalNodes>
          <leafValues>
            -0.0739953071 0.17914322</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -0.0202158783</internalNodes>
          <leafValues>
            0.122179985 -0.105333015</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -0.0220608339</internalNodes>
          <leafValues>
            0.275651932 -0.0454920977</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 0.00158524211</internalNodes>
          <leafValues>
            -0.0979626104 0.139660165</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -0.000877351384</internalNodes>
          <leafValues>
            0.107748389 -0.113249958</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 0.0387015752</internalNodes>
          <leafValues>
            -0.0461005457 0.31229645</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -0.0132197812</internalNodes>
          <leafValues>
            0.174717888 -0.0720538422</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -0.00116560841</internalNodes>
          <leafValues>
            0.159122288 -0.074766174</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 0.00195882563</internalNodes>
          <leafValues>
            0.0532949306 -0.20981954</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -0.00591431465</internalNodes>
          <leafValues>
            0.244389772 -0.0461333096</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -0.00932411104</internalNodes>
          <leafValues>
            0.0967299789 -0.112246275</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 0.0112041868</internalNodes>
          <leafValues>
            -0.0521539785 0.269232452</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -0.00697034784</internalNodes>
          <leafValues>
            0.14732407 -0.0728461221</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -0.0046358062</internalNodes>
          <leafValues>
            0.17198582 -0.0681881309</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 0.000216823333</internalNodes>
          <leafValues>
            0.0580995418 -0.20010516</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -0.000183924814</internalNodes>
          <leafValues>
            -0.193049565 0.0682531744</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -0.00707781408</internalNodes>
          <leafValues>
            0.146088749 -0.0891947523</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -0.000874703284</internalNodes>
          <leafValues>
            0.127622589 -0.0926732272</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -0.0285235848</internalNodes>
          <leafValues>
            -0.274021536 0.0444877483</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -0.011749615</internalNodes>
          <leafValues>
            0.213048398 -0.056992162</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -0.0237809904</internalNodes>
          <leafValues>
            -0.563986778 0.0214708112</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 9.53317285e-05</internalNodes>
          <leafValues>
            -0.13866128 0.0847401172</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -0.0164691452</internalNodes>
          <leafValues>
            0.176411346 -0.0610626936</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 0.0300924852</internalNodes>
          <leafValues>
            0.0289041754 -0.450338125</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -0.0129550174</internalNodes>
          <leafValues>
            -0.258716851 0.0414043516</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -0.0140151838</internalNodes>
          <leafValues>
            -0.171874285 0.0710751787</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -0.0466260463</internalNodes>
          <leafValues>
            0.145040333 -0.0904030353</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -0.0906510204</internalNodes>
          <leafValues>
            0.25306195 -0.0598518215</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 0.00772724207</internalNodes>
          <leafValues>
            -0.0282633845 0.376408011</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 0.117590934</internalNodes>
          <leafValues>
            -0.0348650329 0.311962277</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 0.000997338444</internalNodes>
          <leafValues>
            0.0482257456 -0.238957614</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -0.000924336258</internalNodes>
          <leafValues>
            -0.193231806 0.0552185439</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 0.0138969477</internalNodes>
          <leafValues>
            -0.0284292176 0.380159944</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -0.0243164711</internalNodes>
          <leafValues>
            -0.389980614 0.0295568071</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -0.00213678693</internalNodes>
          <leafValues>
            0.100169681 -0.118706807</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -0.00272856047</internalNodes>
          <leafValues>
            0.146685958 -0.0824560374</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 0.0025569764</internalNodes>
          <leafValues>
            0.021926662 -0.513902724</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -0.000649453257</internalNodes>
          <leafValues>
            -0.225130543 0.0414162427</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 0.00286440412</internalNodes>
          <leafValues>
            -0.100217104 0.101232804</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -0.00102454948</internalNodes>
          <leafValues>
            0.168668687 -0.0644711331</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -0.00382820494</internalNodes>
          <leafValues>
            0.147635847 -0.0658155307</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 0.000445159327</internalNodes>
          <leafValues>
            0.0405443683 -0.252021581</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 0.0019817804</internalNodes>
          <leafValues>
            -0.0539946072 0.173575252</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 0.000353161333</internalNodes>
          <leafValues>
            -0.0878187045 0.147040784</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 0.00313302223</internalNodes>
          <leafValues>
            0.020639427 -0.463559777</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -0.00358299818</internalNodes>
          <leafValues>
            0.157515377 -0.058978416</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -0.152423054</internalNodes>
          <leafValues>
            -0.775477231 0.0124825519</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 0.00740978029</internalNodes>
          <leafValues>
            0.0403829999 -0.214173242</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -4.59984076e-05</internalNodes>
          <leafValues>
            0.104340047 -0.0809137523</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -0.000823208829</internalNodes>
          <leafValues>
            0.127548739 -0.066962339</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 0.0567558818</internalNodes>
          <leafValues>
            0.017360568 -0.539128184</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -0.0466419235</internalNodes>
          <leafValues>
            -0.445141137 0.0171261672</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -0.000951611379</internalNodes>
          <leafValues>
            -0.103465661 0.0804946721</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -0.114309534</internalNodes>
          <leafValues>
            0.601432264 -0.0175529122</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 -0.00261657289</internalNodes>
          <leafValues>
            0.107129321 -0.0802014098</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -0.035671562</internalNodes>
          <leafValues>
            -0.341747224 0.0290610306</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -0.000739998999</internalNodes>
          <leafValues>
            0.071925886 -0.118200257</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 0.00823181123</internalNodes>
          <leafValues>
            -0.0832569301 0.13517502</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 0.0113984291</internalNodes>
          <leafValues>
            0.0294892844 -0.352839202</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -0.00333497813</internalNodes>
          <leafValues>
            0.140175268 -0.0618648008</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -0.00407587364</internalNodes>
          <leafValues>
            0.0841528997 -0.0954283327</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 0.0249464735</internalNodes>
          <leafValues>
            -0.016072901 0.545830131</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -0.0027599819</internalNodes>
          <leafValues>
            -0.195274383 0.0477449074</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 1.71072734e-05</internalNodes>
          <leafValues>
            -0.0899028704 0.0931107998</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 0.0572606549</internalNodes>
          <leafValues>
            0.0176909603 -0.529221356</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -0.000491700252</internalNodes>
          <leafValues>
            0.121046863 -0.0820204169</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 0.00877159648</internalNodes>
          <leafValues>
            0.0235206299 -0.352111787</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -0.0594060495</internalNodes>
          <leafValues>
            -0.608684301 0.0134546403</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 0.00414895173</internalNodes>
          <leafValues>
            0.0370273069 -0.219869226</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -0.0167708863</internalNodes>
          <leafValues>
            0.204595134 -0.0485205278</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 0.00383198587</internalNodes>
          <leafValues>
            -0.0573873408 0.177524939</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -2.11423248e-05</internalNodes>
          <leafValues>
            0.0853002295 -0.117272556</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 0.00116321445</internalNodes>
          <leafValues>
            0.0433907844 -0.224339187</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -0.0040039788</internalNodes>
          <leafValues>
            0.1261089 -0.070023559</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 0.0098463418</internalNodes>
          <leafValues>
            -0.0597262867 0.15230599</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 0.00176280574</internalNodes>
          <leafValues>
            0.0949183032 -0.108134151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -0.00726122502</internalNodes>
          <leafValues>
            0.0866661444 -0.147874385</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -0.312219054</internalNodes>
          <leafValues>
            0.274303049 -0.0387982242</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -5.44145805e-05</internalNodes>
          <leafValues>
            0.0999494269 -0.0895463601</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -0.0010360626</internalNodes>
          <leafValues>
            0.076792866 -0.119597785</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 0.100595072</internalNodes>
          <leafValues>
            -0.0558724552 0.185328245</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 0.11308597</internalNodes>
          <leafValues>
            0.0195620246 -0.607998848</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 3.58286561e-05</internalNodes>
          <leafValues>
            -0.105962224 0.0795590729</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 0.00669212081</internalNodes>
          <leafValues>
            -0.0637162924 0.141035587</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -0.00157653983</internalNodes>
          <leafValues>
            0.122473635 -0.0654243678</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -0.00571829081</internalNodes>
          <leafValues>
            0.118706688 -0.0672641695</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 -0.131209761</internalNodes>
          <leafValues>
            -0.828730345 0.00964749698</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 0.0281471368</internalNodes>
          <leafValues>
            -0.0444892272 0.189292833</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -0.44589746</internalNodes>
          <leafValues>
            -0.801846266 0.0137809925</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -4.00115096e-05</internalNodes>
          <leafValues>
            0.0645143837 -0.133411944</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -0.000832492777</internalNodes>
          <leafValues>
            0.10114903 -0.0867789611</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.33540452</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 750 -0.084052071</internalNodes>
          <leafValues>
            0.24281688 -0.171556428</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -0.0343713239</internalNodes>
          <leafValues>
            0.454590261 -0.0612624735</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 0.0067621218</internalNodes>
          <leafValues>
            -0.0887254626 0.376764685</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 -0.00235027121</internalNodes>
          <leafValues>
            0.146110445 -0.169942573</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -0.0139021948</internalNodes>
          <leafValues>
            0.241123274 -0.1151492</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -0.00733222906</internalNodes>
          <leafValues>
            0.180926546 -0.115869433</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 0.185156226</internalNodes>
          <leafValues>
            -0.0280051399 0.561697304</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -0.00321848691</internalNodes>
          <leafValues>
            0.168589652 -0.115836561</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -0.00153915561</internalNodes>
          <leafValues>
            -0.254890382 0.0645928681</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 0.000314673642</internalNodes>
          <leafValues>
            0.0576212555 -0.307739466</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -0.0144921578</internalNodes>
          <leafValues>
            0.133391291 -0.107689813</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 0.000741561293</internalNodes>
          <leafValues>
            0.0761971623 -0.168781921</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 1.60345935e-05</internalNodes>
          <leafValues>
            -0.100222893 0.151820704</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -0.0220329314</internalNodes>
          <leafValues>
            0.188626155 -0.0668080598</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -0.00127402076</internalNodes>
          <leafValues>
            0.138759166 -0.0908305719</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 0.000477525173</internalNodes>
          <leafValues>
            0.0340941474 -0.339127034</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -0.00130962045</internalNodes>
          <leafValues>
            0.16620636 -0.0706562847</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -0.0135764377</internalNodes>
          <leafValues>
            0.155838042 -0.0760461316</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -0.00244378694</internalNodes>
          <leafValues>
            0.15021053 -0.0763489306</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 0.00318277767</internalNodes>
          <leafValues>
            -0.0813049674 0.213184178</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -0.000181649011</internalNodes>
          <leafValues>
            -0.179448932 0.0739234388</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -0.00864306185</internalNodes>
          <leafValues>
            0.150305867 -0.0804477856</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 0.000179319817</internalNodes>
          <leafValues>
            0.0572746955 -0.197147161</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -0.00119504577</internalNodes>
          <leafValues>
            0.101795673 -0.108067706</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -0.00108041056</internalNodes>
          <leafValues>
            0.120651953 -0.0902545527</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 0.148411721</internalNodes>
          <leafValues>
            -0.0598977022 0.183170572</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 0.00226782914</internalNodes>
          <leafValues>
            0.0603219643 -0.187097788</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -0.000305661815</internalNodes>
          <leafValues>
            0.103630066 -0.105060682</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -0.000727259438</internalNodes>
          <leafValues>
            0.101832047 -0.111333258</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 0.052306287</internalNodes>
          <leafValues>
            0.0278188679 -0.377227724</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -0.00387346116</internalNodes>
          <leafValues>
            0.103297293 -0.104509197</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 0.00961104408</internalNodes>
          <leafValues>
            -0.0625222996 0.189871207</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -0.000325440895</internalNodes>
          <leafValues>
            0.0633744225 -0.202084035</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -0.0313382223</internalNodes>
          <leafValues>
            -0.242612198 0.0485918</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -3.9699542e-05</internalNodes>
          <leafValues>
            0.0905784145 -0.108729944</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -0.000378529716</internalNodes>
          <leafValues>
            -0.247932583 0.0399856754</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -0.00424351636</internalNodes>
          <leafValues>
            0.205245242 -0.0476249829</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 0.0456234179</internalNodes>
          <leafValues>
            0.0158718117 -0.723237097</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -0.00168664742</internalNodes>
          <leafValues>
            -0.194919437 0.0516037904</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -0.00892115571</internalNodes>
          <leafValues>
            0.139435053 -0.0670383275</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 0.0414871015</internalNodes>
          <leafValues>
            0.0410809666 -0.270616323</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -0.00886564795</internalNodes>
          <leafValues>
            -0.468548387 0.0179841537</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -0.0016396346</internalNodes>
          <leafValues>
            0.101808012 -0.0938417464</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 0.011268694</internalNodes>
          <leafValues>
            -0.037139982 0.286350459</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -0.000330682</internalNodes>
          <leafValues>
            -0.195303336 0.0515798703</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -0.0496886075</internalNodes>
          <leafValues>
            0.700150669 -0.0138701666</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -0.00527622085</internalNodes>
          <leafValues>
            0.144405901 -0.0603147373</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 0.0030992087</internalNodes>
          <leafValues>
            -0.062384028 0.177171841</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -0.050978221</internalNodes>
          <leafValues>
            0.397240818 -0.0213490911</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 0.00079138187</internalNodes>
          <leafValues>
            0.0446820855 -0.211256221</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 0.0322254375</internalNodes>
          <leafValues>
            -0.0338264331 0.292455375</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -0.00638574455</internalNodes>
          <leafValues>
            0.14445895 -0.0799985752</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -3.66919412e-05</internalNodes>
          <leafValues>
            0.100585259 -0.0939801633</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -0.00597201893</internalNodes>
          <leafValues>
            0.0915514678 -0.101699434</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -0.000547472038</internalNodes>
          <leafValues>
            0.103110597 -0.0950789079</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 0.0643065423</internalNodes>
          <leafValues>
            -0.0492039546 0.189093411</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 0.00294508459</internalNodes>
          <leafValues>
            -0.098808676 0.103302039</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -0.00114882132</internalNodes>
          <leafValues>
            -0.238110214 0.0391718969</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -0.00306201633</internalNodes>
          <leafValues>
            0.145774439 -0.0663035363</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -0.0060129026</internalNodes>
          <leafValues>
            -0.369620442 0.0241959989</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -0.000438943418</internalNodes>
          <leafValues>
            0.0977321416 -0.0968447477</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 0.0234997347</internalNodes>
          <leafValues>
            -0.0425493158 0.219868526</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 0.000398523</internalNodes>
          <leafValues>
            0.0797790512 -0.122728482</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -0.0443806425</internalNodes>
          <leafValues>
            0.165165186 -0.0539043956</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -0.00370160327</internalNodes>
          <leafValues>
            -0.204029083 0.0454676747</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -0.00596148334</internalNodes>
          <leafValues>
            0.100716494 -0.0862610713</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -0.00479491893</internalNodes>
          <leafValues>
            0.0611908473 -0.151267856</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 0.0354361385</internalNodes>
          <leafValues>
            -0.0230182037 0.389103621</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 0.00171529572</internalNodes>
          <leafValues>
            0.0453464575 -0.225614443</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -3.91255708e-05</internalNodes>
          <leafValues>
            0.104377821 -0.0826058909</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -0.0142221106</internalNodes>
          <leafValues>
            0.172024742 -0.0465720706</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 0.00961073674</internalNodes>
          <leafValues>
            -0.05443082 0.17688702</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -0.0447366238</internalNodes>
          <leafValues>
            -0.613852859 0.0149971554</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 0.0122751445</internalNodes>
          <leafValues>
            0.0216103755 -0.345967233</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 0.130438209</internalNodes>
          <leafValues>
            0.0096456958 -0.790545046</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -0.000793589279</internalNodes>
          <leafValues>
            0.129539743 -0.0745679811</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -0.00331732514</internalNodes>
          <leafValues>
            0.134024397 -0.0598107055</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 0.0033437612</internalNodes>
          <leafValues>
            -0.0417883322 0.211211652</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 0.0235507283</internalNodes>
          <leafValues>
            -0.0277827792 0.30330801</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -0.00184010202</internalNodes>
          <leafValues>
            -0.27722609 0.0331884772</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 0.000750226318</internalNodes>
          <leafValues>
            0.0445517637 -0.196398661</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -0.100819007</internalNodes>
          <leafValues>
            -0.660763323 0.0120129697</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 0.000669775764</internalNodes>
          <leafValues>
            0.0467340462 -0.181050941</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 0.0800423324</internalNodes>
          <leafValues>
            -0.0296217576 0.352975756</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -5.06871365e-05</internalNodes>
          <leafValues>
            0.0939148888 -0.100154981</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 0.0728862211</internalNodes>
          <leafValues>
            -0.0132284295 0.70289582</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -0.00165565917</internalNodes>
          <leafValues>
            0.128753021 -0.0688125789</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 0.00241965288</internalNodes>
          <leafValues>
            -0.0629025027 0.150093451</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 0.0323571488</internalNodes>
          <leafValues>
            0.0287542306 -0.279026896</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -6.2196792e-05</internalNodes>
          <leafValues>
            0.0717420503 -0.117373273</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 0.00494060339</internalNodes>
          <leafValues>
            -0.049370762 0.207488656</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -0.232390583</internalNodes>
          <leafValues>
            -0.718170047 0.0148447994</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 0.00157070707</internalNodes>
          <leafValues>
            0.0113091422 -0.572332144</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -0.0777998343</internalNodes>
          <leafValues>
            -0.759987354 0.00930800289</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 0.00033981161</internalNodes>
          <leafValues>
            0.0554458462 -0.144079059</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 0.0315207243</internalNodes>
          <leafValues>
            0.00689439848 -0.974435091</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -0.011071533</internalNodes>
          <leafValues>
            0.148281947 -0.0557966419</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 0.00913676713</internalNodes>
          <leafValues>
            -0.0604995117 0.130735978</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -0.00422916654</internalNodes>
          <leafValues>
            0.0921572894 -0.090012908</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -0.0392789841</internalNodes>
          <leafValues>
            -0.417598605 0.0189867839</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.34029698</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 807 -0.0567462444</internalNodes>
          <leafValues>
            0.206682459 -0.177849457</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -0.0019389448</internalNodes>
          <leafValues>
            0.128023252 -0.225050434</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 0.00331738149</internalNodes>
          <leafValues>
            -0.0990081951 0.257783979</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -0.0216965862</internalNodes>
          <leafValues>
            0.226700947 -0.0770275146</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 0.0181926303</internalNodes>
          <leafValues>
            -0.0520142242 0.302276999</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 -0.257130444</internalNodes>
          <leafValues>
            0.203035846 -0.0923243761</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 0.0346079394</internalNodes>
          <leafValues>
            0.0565653071 -0.299930036</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -0.0262776036</internalNodes>
          <leafValues>
            0.255947351 -0.0504160747</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -0.019095229</internalNodes>
          <leafValues>
            0.175859034 -0.0815584287</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -0.000552003388</internalNodes>
          <leafValues>
            -0.248625517 0.0527035743</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -0.00104746199</internalNodes>
          <leafValues>
            0.158225328 -0.0856302381</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 0.00165714533</internalNodes>
          <leafValues>
            -0.0680637136 0.228370011</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 0.000467804348</internalNodes>
          <leafValues>
            0.0670583621 -0.209268138</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 0.0119806677</internalNodes>
          <leafValues>
            -0.0572759919 0.289648056</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -0.00251462171</internalNodes>
          <leafValues>
            0.116369598 -0.137711376</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 0.00683175959</internalNodes>
          <leafValues>
            -0.107507199 0.111312732</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 0.00405586511</internalNodes>
          <leafValues>
            0.0237994734 -0.53612572</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 0.00213198783</internalNodes>
          <leafValues>
            0.0776434466 -0.154808387</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 0.000703968573</internalNodes>
          <leafValues>
            0.0285497773 -0.354817271</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 -0.00145333738</internalNodes>
          <leafValues>
            0.112010337 -0.0987355784</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -0.00181980198</internalNodes>
          <leafValues>
            -0.240425929 0.0502764769</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -0.00379825849</internalNodes>
          <leafValues>
            0.172664315 -0.0739566907</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 0.0126689095</internalNodes>
          <leafValues>
            0.0648408234 -0.168448672</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -0.197571278</internalNodes>
          <leafValues>
            0.323069036 -0.0399406329</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 0.000190663326</internalNodes>
          <leafValues>
            0.059114147 -0.185825467</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -0.0188536737</internalNodes>
          <leafValues>
            0.259974629 -0.0401483849</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -0.00219016755</internalNodes>
          <leafValues>
            0.127657771 -0.0838403255</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -0.00152367319</internalNodes>
          <leafValues>
            -0.123329081 0.0925945789</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -0.027339641</internalNodes>
          <leafValues>
            0.111556679 -0.105226293</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -0.105330169</internalNodes>
          <leafValues>
            0.202113628 -0.0549541302</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -0.00209047832</internalNodes>
          <leafValues>
            0.124177314 -0.0802164599</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -0.000896517187</internalNodes>
          <leafValues>
            -0.152558461 0.061902862</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 -0.00957367942</internalNodes>
          <leafValues>
            -0.270786077 0.0352359861</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -0.014178006</internalNodes>
          <leafValues>
            0.259426266 -0.0345488973</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 0.00241800817</internalNodes>
          <leafValues>
            -0.0693001598 0.169069648</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -0.00627156952</internalNodes>
          <leafValues>
            0.136883602 -0.0707188621</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -0.000682392623</internalNodes>
          <leafValues>
            0.0848964155 -0.105727077</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -0.0145593993</internalNodes>
          <leafValues>
            0.0720709786 -0.13310945</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -0.00196886295</internalNodes>
          <leafValues>
            0.119382359 -0.0861059129</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 -0.0730169415</internalNodes>
          <leafValues>
            -0.233412534 0.0412660874</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -0.188970596</internalNodes>
          <leafValues>
            -0.479314446 0.0229209587</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -0.00367058907</internalNodes>
          <leafValues>
            0.104587369 -0.0919591561</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -0.0116591956</internalNodes>
          <leafValues>
            0.177224889 -0.0568345934</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -0.00147989718</internalNodes>
          <leafValues>
            0.120125853 -0.0762189329</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -0.00400459021</internalNodes>
          <leafValues>
            0.142846912 -0.0790299252</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 0.000516911503</internalNodes>
          <leafValues>
            0.0582637638 -0.179293364</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 4.04398197e-05</internalNodes>
          <leafValues>
            -0.0980017334 0.0983586535</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -0.126416102</internalNodes>
          <leafValues>
            0.267074823 -0.0360279381</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -0.000573881087</internalNodes>
          <leafValues>
            -0.15104723 0.0663066134</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 3.62473802e-05</internalNodes>
          <leafValues>
            -0.0935507342 0.100917049</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 0.248479873</internalNodes>
          <leafValues>
            0.023697447 -0.3960298</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 0.0100375898</internalNodes>
          <leafValues>
            0.0337282084 -0.249212772</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -0.00340526598</internalNodes>
          <leafValues>
            0.104586609 -0.0837993398</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 0.00715747662</internalNodes>
          <leafValues>
            -0.0555755608 0.185232639</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 0.00754243974</internalNodes>
          <leafValues>
            0.0288286339 -0.358227879</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -0.00134825124</internalNodes>
          <leafValues>
            0.0910845622 -0.0978985354</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -0.0283095445</internalNodes>
          <leafValues>
            -0.25457269 0.0433020443</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -0.00822087377</internalNodes>
          <leafValues>
            0.152813852 -0.0602060854</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 0.0167992208</internalNodes>
          <leafValues>
            -0.041282814 0.210790649</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -0.0382286906</internalNodes>
          <leafValues>
            -0.353937954 0.0247081369</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 0.187249869</internalNodes>
          <leafValues>
            -0.0119759422 0.850645185</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -0.000319552317</internalNodes>
          <leafValues>
            0.06724976 -0.143554673</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -0.180452377</internalNodes>
          <leafValues>
            0.809602082 -0.010957039</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 0.0416716412</internalNodes>
          <leafValues>
            -0.0272766333 0.323516905</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -0.0996879414</internalNodes>
          <leafValues>
            0.594048142 -0.0134052848</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 0.0379961208</internalNodes>
          <leafValues>
            -0.0399937518 0.226431414</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -0.10639967</internalNodes>
          <leafValues>
            0.166690305 -0.0563417077</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -0.000410139153</internalNodes>
          <leafValues>
            0.108836465 -0.0822278112</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 0.00387195451</internalNodes>
          <leafValues>
            -0.0353756286 0.22496596</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 0.0824336112</internalNodes>
          <leafValues>
            -0.0127229821 0.653514504</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 -0.00210689288</internalNodes>
          <leafValues>
            0.10191188 -0.0824823529</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -0.00798458606</internalNodes>
          <leafValues>
            0.140830085 -0.0681088418</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -0.00983195007</internalNodes>
          <leafValues>
            0.225884721 -0.0348574705</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -0.00197694241</internalNodes>
          <leafValues>
            0.129720658 -0.0654291064</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 0.00912707765</internalNodes>
          <leafValues>
            -0.0534815341 0.164843887</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -4.379249e-05</internalNodes>
          <leafValues>
            0.108589925 -0.103034414</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -3.64703519e-05</internalNodes>
          <leafValues>
            0.0659841225 -0.137680724</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -0.0521257818</internalNodes>
          <leafValues>
            -0.333897948 0.0294734705</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 0.000313841825</internalNodes>
          <leafValues>
            0.050866764 -0.169442549</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 0.018102318</internalNodes>
          <leafValues>
            0.0371229425 -0.235526651</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -0.0458720848</internalNodes>
          <leafValues>
            0.403398901 -0.0217223316</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 -0.0418700054</internalNodes>
          <leafValues>
            -0.615680993 0.0150942625</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -0.0147370789</internalNodes>
          <leafValues>
            0.183059588 -0.0470532253</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 0.00995006412</internalNodes>
          <leafValues>
            -0.0465759523 0.188468233</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 0.000475686917</internalNodes>
          <leafValues>
            0.0611577034 -0.155528903</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -0.00843346771</internalNodes>
          <leafValues>
            0.101740792 -0.0927458107</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -0.0380137861</internalNodes>
          <leafValues>
            -0.451019794 0.0177052058</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -0.00337089971</internalNodes>
          <leafValues>
            0.165380716 -0.0512150712</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -0.0186691042</internalNodes>
          <leafValues>
            -0.306184709 0.0281233564</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 -0.0272508264</internalNodes>
          <leafValues>
            0.214217618 -0.0431511477</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 0.000441687414</internalNodes>
          <leafValues>
            0.0656266734 -0.133575395</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 -0.151283056</internalNodes>
          <leafValues>
            -0.589766383 0.0163600184</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 0.070927009</internalNodes>
          <leafValues>
            -0.0628679767 0.142751232</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 0.00230099401</internalNodes>
          <leafValues>
            -0.106925353 0.0975767151</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -0.0607924685</internalNodes>
          <leafValues>
            -0.244305745 0.0369310752</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -0.0128101595</internalNodes>
          <leafValues>
            0.121322788 -0.0848858729</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -0.000312183925</internalNodes>
          <leafValues>
            -0.189017728 0.0450126752</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 0.000730798347</internalNodes>
          <leafValues>
            -0.0863591582 0.108339369</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 -0.0017242108</internalNodes>
          <leafValues>
            0.112896703 -0.0728768483</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -0.00111632468</internalNodes>
          <leafValues>
            0.107230574 -0.0810576901</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>
          0 11 2 7 -1.</_>
        <_>
          1 11 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 15 8 -1.</_>
        <_>
          9 12 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 7 2 8 -1.</_>
        <_>
          23 7 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 16 3 -1.</_>
        <_>
          8 5 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 3 -1.</_>
        <_>
          5 3 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 4 7 -1.</_>
        <_>
          21 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 3 13 -1.</_>
        <_>
          22 5 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 4 2 -1.</_>
        <_>
          10 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 11 4 -1.</_>
        <_>
          5 3 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 14 -1.</_>
        <_>
          2 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 2 2 -1.</_>
        <_>
          12 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 15 3 -1.</_>
        <_>
          4 6 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 17 3 -1.</_>
        <_>
          0 14 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 15 3 -1.</_>
        <_>
          2 16 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 4 8 -1.</_>
        <_>
          3 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 2 2 -1.</_>
        <_>
          10 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 9 6 -1.</_>
        <_>
          18 1 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 9 16 -1.</_>
        <_>
          18 0 3 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 16 3 -1.</_>
        <_>
          3 15 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 10 3 -1.</_>
        <_>
          7 13 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 2 1 -1.</_>
        <_>
          15 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 2 4 -1.</_>
        <_>
          14 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 16 2 1 -1.</_>
        <_>
          23 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 3 4 -1.</_>
        <_>
          21 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 1 2 11 -1.</_>
        <_>
          23 1 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 11 -1.</_>
        <_>
          1 6 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 4 9 -1.</_>
        <_>
          21 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 21 10 -1.</_>
        <_>
          2 12 21 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 8 4 -1.</_>
        <_>
          19 2 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 3 1 -1.</_>
        <_>
          9 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 9 5 -1.</_>
        <_>
          18 9 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 3 -1.</_>
        <_>
          6 5 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 11 3 -1.</_>
        <_>
          5 3 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 4 4 6 -1.</_>
        <_>
          22 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 4 -1.</_>
        <_>
          2 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 6 5 -1.</_>
        <_>
          20 3 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 10 4 -1.</_>
        <_>
          5 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 4 -1.</_>
        <_>
          0 15 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 3 1 -1.</_>
        <_>
          12 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 4 8 -1.</_>
        <_>
          15 10 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 12 6 -1.</_>
        <_>
          5 1 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 21 3 -1.</_>
        <_>
          1 14 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 19 3 -1.</_>
        <_>
          3 6 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 16 3 -1.</_>
        <_>
          3 8 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 9 -1.</_>
        <_>
          4 9 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 22 3 -1.</_>
        <_>
          1 7 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 12 2 -1.</_>
        <_>
          16 9 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 7 -1.</_>
        <_>
          3 4 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 8 -1.</_>
        <_>
          5 6 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 21 18 -1.</_>
        <_>
          10 6 7 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 8 2 6 -1.</_>
        <_>
          21 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 4 8 -1.</_>
        <_>
          19 1 2 4 2.</_>
        <_>
          21 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 21 3 -1.</_>
        <_>
          0 4 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 10 3 -1.</_>
        <_>
          5 2 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 8 -1.</_>
        <_>
          2 0 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 2 3 -1.</_>
        <_>
          11 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 15 6 -1.</_>
        <_>
          2 14 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 3 3 -1.</_>
        <_>
          20 1 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 3 3 -1.</_>
        <_>
          10 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 20 3 -1.</_>
        <_>
          9 14 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 2 14 -1.</_>
        <_>
          19 0 1 7 2.</_>
        <_>
          20 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 3 10 -1.</_>
        <_>
          22 3 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 2 2 12 -1.</_>
        <_>
          23 2 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 15 10 -1.</_>
        <_>
          0 12 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 21 3 -1.</_>
        <_>
          2 5 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 24 2 -1.</_>
        <_>
          6 4 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 4 1 -1.</_>
        <_>
          11 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 3 -1.</_>
        <_>
          7 15 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 13 -1.</_>
        <_>
          2 5 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 7 -1.</_>
        <_>
          1 4 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 18 3 -1.</_>
        <_>
          3 15 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 10 -1.</_>
        <_>
          15 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 2 -1.</_>
        <_>
          9 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 3 2 6 -1.</_>
        <_>
          22 3 1 3 2.</_>
        <_>
          23 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 4 1 -1.</_>
        <_>
          12 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 3 4 -1.</_>
        <_>
          1 9 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 18 3 -1.</_>
        <_>
          4 16 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 18 3 -1.</_>
        <_>
          3 6 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 9 5 -1.</_>
        <_>
          18 7 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 4 13 -1.</_>
        <_>
          22 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 21 6 -1.</_>
        <_>
          7 13 7 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 15 3 -1.</_>
        <_>
          4 2 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 2 -1.</_>
        <_>
          7 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 8 3 -1.</_>
        <_>
          7 11 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 12 6 -1.</_>
        <_>
          15 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 18 3 -1.</_>
        <_>
          9 12 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 4 2 -1.</_>
        <_>
          15 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 3 -1.</_>
        <_>
          2 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 19 2 -1.</_>
        <_>
          4 7 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 8 -1.</_>
        <_>
          4 1 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 14 3 -1.</_>
        <_>
          6 12 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 4 1 -1.</_>
        <_>
          10 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 6 6 -1.</_>
        <_>
          20 11 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 3 1 -1.</_>
        <_>
          20 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 10 6 -1.</_>
        <_>
          8 13 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 5 6 -1.</_>
        <_>
          0 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 11 3 -1.</_>
        <_>
          6 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 14 1 4 -1.</_>
        <_>
          23 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 7 3 9 -1.</_>
        <_>
          22 7 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 3 1 -1.</_>
        <_>
          10 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 6 1 -1.</_>
        <_>
          2 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 8 1 -1.</_>
        <_>
          15 3 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 1 -1.</_>
        <_>
          12 0 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 14 -1.</_>
        <_>
          12 3 9 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 21 7 -1.</_>
        <_>
          7 5 7 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 13 -1.</_>
        <_>
          3 3 6 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 5 -1.</_>
        <_>
          1 12 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 8 -1.</_>
        <_>
          7 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 4 3 -1.</_>
        <_>
          22 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 3 8 -1.</_>
        <_>
          22 9 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 4 -1.</_>
        <_>
          12 11 1 2 2.</_>
        <_>
          13 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 14 3 -1.</_>
        <_>
          4 7 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 2 -1.</_>
        <_>
          13 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 4 -1.</_>
        <_>
          7 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 12 3 -1.</_>
        <_>
          2 16 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 7 3 -1.</_>
        <_>
          6 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 1 -1.</_>
        <_>
          13 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 5 -1.</_>
        <_>
          1 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 12 9 -1.</_>
        <_>
          16 5 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 5 6 -1.</_>
        <_>
          19 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 21 9 -1.</_>
        <_>
          7 5 7 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 4 -1.</_>
        <_>
          3 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 11 3 -1.</_>
        <_>
          5 1 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 9 12 -1.</_>
        <_>
          15 4 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 4 8 -1.</_>
        <_>
          21 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 10 -1.</_>
        <_>
          2 2 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 10 -1.</_>
        <_>
          2 7 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 8 1 -1.</_>
        <_>
          9 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 2 -1.</_>
        <_>
          19 1 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 12 3 -1.</_>
        <_>
          3 14 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 15 3 -1.</_>
        <_>
          5 14 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 3 2 -1.</_>
        <_>
          15 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 16 8 -1.</_>
        <_>
          8 11 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 12 3 -1.</_>
        <_>
          8 8 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 5 16 -1.</_>
        <_>
          5 5 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 3 -1.</_>
        <_>
          3 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 12 3 -1.</_>
        <_>
          4 12 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 6 -1.</_>
        <_>
          3 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 9 -1.</_>
        <_>
          0 8 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 1 -1.</_>
        <_>
          8 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 10 3 -1.</_>
        <_>
          8 2 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 24 3 -1.</_>
        <_>
          8 12 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 19 10 -1.</_>
        <_>
          2 13 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 10 -1.</_>
        <_>
          0 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 9 4 -1.</_>
        <_>
          4 3 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 18 -1.</_>
        <_>
          9 9 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 6 -1.</_>
        <_>
          4 9 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 20 15 -1.</_>
        <_>
          13 2 10 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 2 14 -1.</_>
        <_>
          21 0 1 7 2.</_>
        <_>
          22 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 2 7 -1.</_>
        <_>
          22 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 18 3 -1.</_>
        <_>
          3 4 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 18 3 -1.</_>
        <_>
          4 4 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 2 6 -1.</_>
        <_>
          0 7 1 3 2.</_>
        <_>
          1 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 15 6 2 -1.</_>
        <_>
          21 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 3 3 -1.</_>
        <_>
          9 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 8 -1.</_>
        <_>
          2 3 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 14 3 -1.</_>
        <_>
          6 13 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 6 12 -1.</_>
        <_>
          16 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 2 -1.</_>
        <_>
          8 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 9 3 -1.</_>
        <_>
          15 3 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 10 -1.</_>
        <_>
          20 0 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 1 3 -1.</_>
        <_>
          14 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 2 3 -1.</_>
        <_>
          1 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 10 6 -1.</_>
        <_>
          10 4 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 4 13 -1.</_>
        <_>
          22 5 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 14 10 -1.</_>
        <_>
          7 13 14 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 13 2 2 -1.</_>
        <_>
          23 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 2 3 -1.</_>
        <_>
          10 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 6 9 -1.</_>
        <_>
          3 7 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 17 3 -1.</_>
        <_>
          1 15 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 12 3 -1.</_>
        <_>
          15 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 6 8 -1.</_>
        <_>
          14 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 12 3 -1.</_>
        <_>
          4 15 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 20 3 -1.</_>
        <_>
          1 16 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 10 1 -1.</_>
        <_>
          19 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 4 -1.</_>
        <_>
          3 2 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 3 -1.</_>
        <_>
          8 7 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 4 16 -1.</_>
        <_>
          12 6 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 16 -1.</_>
        <_>
          8 1 8 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 20 3 -1.</_>
        <_>
          3 9 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 18 3 -1.</_>
        <_>
          4 10 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 15 6 -1.</_>
        <_>
          11 9 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 5 3 -1.</_>
        <_>
          6 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 3 5 -1.</_>
        <_>
          22 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 7 2 4 -1.</_>
        <_>
          23 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 6 1 -1.</_>
        <_>
          10 17 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 22 15 -1.</_>
        <_>
          13 3 11 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 8 3 -1.</_>
        <_>
          7 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 3 2 -1.</_>
        <_>
          19 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 8 3 -1.</_>
        <_>
          8 3 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 9 -1.</_>
        <_>
          1 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 3 -1.</_>
        <_>
          7 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 16 5 -1.</_>
        <_>
          4 13 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 6 -1.</_>
        <_>
          6 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 8 3 -1.</_>
        <_>
          6 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 4 3 11 -1.</_>
        <_>
          21 4 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 7 3 -1.</_>
        <_>
          8 14 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 16 3 -1.</_>
        <_>
          3 12 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 18 3 -1.</_>
        <_>
          8 11 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 12 1 -1.</_>
        <_>
          7 15 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 12 4 -1.</_>
        <_>
          5 16 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 8 -1.</_>
        <_>
          2 5 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 2 7 -1.</_>
        <_>
          2 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 1 -1.</_>
        <_>
          6 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 3 2 -1.</_>
        <_>
          20 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 1 10 -1.</_>
        <_>
          20 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 5 8 -1.</_>
        <_>
          19 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 24 5 -1.</_>
        <_>
          8 5 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 14 10 -1.</_>
        <_>
          9 4 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 3 3 -1.</_>
        <_>
          12 15 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 10 10 -1.</_>
        <_>
          12 13 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 8 5 -1.</_>
        <_>
          16 2 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 8 10 -1.</_>
        <_>
          20 1 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 12 3 -1.</_>
        <_>
          13 5 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 4 1 -1.</_>
        <_>
          13 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 2 16 -1.</_>
        <_>
          21 0 1 8 2.</_>
        <_>
          22 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 16 -1.</_>
        <_>
          1 0 3 8 2.</_>
        <_>
          4 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 12 -1.</_>
        <_>
          0 8 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 15 -1.</_>
        <_>
          7 7 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 2 -1.</_>
        <_>
          0 5 6 1 2.</_>
        <_>
          6 6 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 10 -1.</_>
        <_>
          0 0 2 5 2.</_>
        <_>
          2 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 1 -1.</_>
        <_>
          12 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 1 8 -1.</_>
        <_>
          3 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 15 2 -1.</_>
        <_>
          0 12 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 21 1 -1.</_>
        <_>
          9 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 8 9 -1.</_>
        <_>
          18 9 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 1 -1.</_>
        <_>
          9 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 6 -1.</_>
        <_>
          18 0 1 3 2.</_>
        <_>
          19 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 6 -1.</_>
        <_>
          16 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 8 3 -1.</_>
        <_>
          18 12 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 8 6 -1.</_>
        <_>
          15 1 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 19 10 -1.</_>
        <_>
          4 12 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 3 -1.</_>
        <_>
          3 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 21 4 -1.</_>
        <_>
          3 3 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 3 -1.</_>
        <_>
          2 6 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 19 2 -1.</_>
        <_>
          4 6 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 3 -1.</_>
        <_>
          6 16 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 8 4 7 -1.</_>
        <_>
          21 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 4 4 -1.</_>
        <_>
          19 3 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 8 14 -1.</_>
        <_>
          1 1 4 7 2.</_>
        <_>
          5 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 4 11 -1.</_>
        <_>
          21 2 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 6 6 -1.</_>
        <_>
          16 10 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 3 1 -1.</_>
        <_>
          15 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 2 -1.</_>
        <_>
          13 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 22 6 -1.</_>
        <_>
          0 10 22 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 6 1 -1.</_>
        <_>
          10 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 11 3 -1.</_>
        <_>
          9 15 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 12 2 -1.</_>
        <_>
          16 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 16 2 2 -1.</_>
        <_>
          22 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 12 3 -1.</_>
        <_>
          11 10 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 18 9 -1.</_>
        <_>
          10 9 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 9 -1.</_>
        <_>
          1 4 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 10 3 -1.</_>
        <_>
          4 2 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 5 10 -1.</_>
        <_>
          18 7 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 7 -1.</_>
        <_>
          10 0 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 14 3 -1.</_>
        <_>
          5 11 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 13 3 -1.</_>
        <_>
          5 11 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 16 6 -1.</_>
        <_>
          4 12 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 9 -1.</_>
        <_>
          9 0 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 16 13 -1.</_>
        <_>
          12 2 8 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 11 8 -1.</_>
        <_>
          8 5 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 7 -1.</_>
        <_>
          4 11 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 24 4 -1.</_>
        <_>
          0 12 12 2 2.</_>
        <_>
          12 14 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 18 3 -1.</_>
        <_>
          3 14 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 13 1 2 -1.</_>
        <_>
          23 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 3 -1.</_>
        <_>
          6 15 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 13 -1.</_>
        <_>
          3 4 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 12 2 -1.</_>
        <_>
          6 11 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 11 3 -1.</_>
        <_>
          8 8 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 6 9 -1.</_>
        <_>
          12 8 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 5 -1.</_>
        <_>
          10 4 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 4 2 -1.</_>
        <_>
          19 5 2 1 2.</_>
        <_>
          21 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 7 8 -1.</_>
        <_>
          17 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 9 3 -1.</_>
        <_>
          7 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 6 6 -1.</_>
        <_>
          14 11 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 8 5 -1.</_>
        <_>
          18 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 11 2 6 -1.</_>
        <_>
          22 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 14 -1.</_>
        <_>
          0 2 1 7 2.</_>
        <_>
          1 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 2 8 -1.</_>
        <_>
          20 2 1 4 2.</_>
        <_>
          21 6 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 1 6 -1.</_>
        <_>
          7 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 2 -1.</_>
        <_>
          3 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 15 3 -1.</_>
        <_>
          13 13 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 4 2 -1.</_>
        <_>
          16 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 19 4 -1.</_>
        <_>
          3 15 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 2 -1.</_>
        <_>
          14 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 18 5 -1.</_>
        <_>
          7 9 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 9 3 -1.</_>
        <_>
          18 16 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 12 -1.</_>
        <_>
          2 1 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 1 -1.</_>
        <_>
          6 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 10 3 -1.</_>
        <_>
          14 7 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 7 4 -1.</_>
        <_>
          3 11 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 18 3 -1.</_>
        <_>
          6 13 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 8 8 -1.</_>
        <_>
          8 13 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 6 3 -1.</_>
        <_>
          6 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 12 12 -1.</_>
        <_>
          12 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 7 4 -1.</_>
        <_>
          5 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 3 -1.</_>
        <_>
          7 1 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 1 8 -1.</_>
        <_>
          1 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 10 2 -1.</_>
        <_>
          8 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 6 2 -1.</_>
        <_>
          17 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 14 -1.</_>
        <_>
          3 1 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 13 6 -1.</_>
        <_>
          1 4 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 9 2 -1.</_>
        <_>
          18 9 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 15 8 -1.</_>
        <_>
          4 13 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 20 2 -1.</_>
        <_>
          7 4 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 2 1 -1.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 9 4 -1.</_>
        <_>
          3 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 1 10 -1.</_>
        <_>
          16 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 15 3 -1.</_>
        <_>
          3 15 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 2 3 -1.</_>
        <_>
          12 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 1 -1.</_>
        <_>
          12 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 3 -1.</_>
        <_>
          17 2 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 5 16 -1.</_>
        <_>
          12 6 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 19 2 -1.</_>
        <_>
          1 7 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 1 -1.</_>
        <_>
          2 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 6 -1.</_>
        <_>
          2 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 4 1 -1.</_>
        <_>
          14 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 18 9 -1.</_>
        <_>
          8 9 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 3 -1.</_>
        <_>
          12 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 10 3 -1.</_>
        <_>
          6 14 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 4 1 -1.</_>
        <_>
          3 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 14 6 -1.</_>
        <_>
          4 14 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 12 -1.</_>
        <_>
          14 1 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 4 7 -1.</_>
        <_>
          22 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 3 -1.</_>
        <_>
          8 1 8 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 17 2 -1.</_>
        <_>
          3 5 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 4 -1.</_>
        <_>
          4 3 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 11 16 -1.</_>
        <_>
          7 6 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 14 3 -1.</_>
        <_>
          3 10 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 3 6 -1.</_>
        <_>
          4 10 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 8 2 -1.</_>
        <_>
          7 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 2 4 -1.</_>
        <_>
          21 4 1 2 2.</_>
        <_>
          22 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 2 6 -1.</_>
        <_>
          0 10 1 3 2.</_>
        <_>
          1 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 11 3 -1.</_>
        <_>
          11 9 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 4 4 8 -1.</_>
        <_>
          20 4 2 4 2.</_>
        <_>
          22 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 4 3 -1.</_>
        <_>
          6 2 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 22 15 -1.</_>
        <_>
          12 2 11 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 24 16 -1.</_>
        <_>
          0 2 12 8 2.</_>
        <_>
          12 10 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 6 9 -1.</_>
        <_>
          18 10 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 3 3 -1.</_>
        <_>
          5 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 9 3 -1.</_>
        <_>
          10 16 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 4 10 -1.</_>
        <_>
          10 4 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 6 -1.</_>
        <_>
          10 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 2 1 -1.</_>
        <_>
          7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 6 1 -1.</_>
        <_>
          20 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 2 2 -1.</_>
        <_>
          16 13 1 1 2.</_>
        <_>
          17 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 11 8 -1.</_>
        <_>
          13 5 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 12 -1.</_>
        <_>
          1 6 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          0 0 1 6 2.</_>
        <_>
          1 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          1 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 3 2 -1.</_>
        <_>
          12 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 14 3 -1.</_>
        <_>
          8 4 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 2 8 -1.</_>
        <_>
          1 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 4 -1.</_>
        <_>
          2 11 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 3 -1.</_>
        <_>
          4 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 12 -1.</_>
        <_>
          5 5 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 18 3 -1.</_>
        <_>
          6 5 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 12 11 -1.</_>
        <_>
          11 6 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 5 2 -1.</_>
        <_>
          10 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 4 -1.</_>
        <_>
          5 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 16 16 -1.</_>
        <_>
          3 6 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 6 4 -1.</_>
        <_>
          8 13 3 2 2.</_>
        <_>
          11 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 5 6 -1.</_>
        <_>
          17 4 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 17 3 -1.</_>
        <_>
          5 10 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 13 3 -1.</_>
        <_>
          8 8 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 10 11 -1.</_>
        <_>
          19 0 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 6 4 -1.</_>
        <_>
          21 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 8 14 -1.</_>
        <_>
          16 0 4 7 2.</_>
        <_>
          20 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 2 10 -1.</_>
        <_>
          15 4 1 5 2.</_>
        <_>
          16 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 1 -1.</_>
        <_>
          10 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 3 -1.</_>
        <_>
          7 9 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 6 -1.</_>
        <_>
          0 4 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 9 -1.</_>
        <_>
          8 8 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 2 -1.</_>
        <_>
          0 5 3 1 2.</_>
        <_>
          3 6 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 18 -1.</_>
        <_>
          3 0 3 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 13 6 -1.</_>
        <_>
          9 4 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 13 8 -1.</_>
        <_>
          8 14 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 8 3 -1.</_>
        <_>
          17 8 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 14 3 -1.</_>
        <_>
          10 6 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 18 -1.</_>
        <_>
          10 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 6 -1.</_>
        <_>
          8 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 4 2 -1.</_>
        <_>
          20 6 2 1 2.</_>
        <_>
          22 7 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 12 1 -1.</_>
        <_>
          12 15 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 1 -1.</_>
        <_>
          2 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 22 3 -1.</_>
        <_>
          2 8 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 6 2 3 -1.</_>
        <_>
          23 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 1 -1.</_>
        <_>
          8 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 2 2 15 -1.</_>
        <_>
          22 7 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 2 8 -1.</_>
        <_>
          18 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 3 3 -1.</_>
        <_>
          1 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 6 2 -1.</_>
        <_>
          11 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 10 1 -1.</_>
        <_>
          14 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 3 3 -1.</_>
        <_>
          19 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 4 3 -1.</_>
        <_>
          21 2 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 12 6 -1.</_>
        <_>
          4 5 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 7 6 -1.</_>
        <_>
          17 12 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 8 -1.</_>
        <_>
          0 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 6 -1.</_>
        <_>
          14 6 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 6 3 -1.</_>
        <_>
          9 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 9 3 -1.</_>
        <_>
          7 12 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 16 12 -1.</_>
        <_>
          12 1 8 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 9 16 -1.</_>
        <_>
          10 6 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 18 -1.</_>
        <_>
          0 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 6 -1.</_>
        <_>
          12 0 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 15 3 3 -1.</_>
        <_>
          21 16 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 4 -1.</_>
        <_>
          2 5 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 9 5 -1.</_>
        <_>
          6 3 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 16 14 -1.</_>
        <_>
          13 2 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 4 3 -1.</_>
        <_>
          6 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 16 2 -1.</_>
        <_>
          5 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 3 -1.</_>
        <_>
          3 3 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 15 2 -1.</_>
        <_>
          7 4 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 5 -1.</_>
        <_>
          8 1 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 6 3 -1.</_>
        <_>
          14 13 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 3 3 -1.</_>
        <_>
          16 15 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 15 3 -1.</_>
        <_>
          7 11 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 21 3 -1.</_>
        <_>
          3 11 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 9 1 8 -1.</_>
        <_>
          23 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 6 -1.</_>
        <_>
          5 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 4 2 -1.</_>
        <_>
          10 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 8 -1.</_>
        <_>
          16 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 6 6 -1.</_>
        <_>
          18 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 11 4 -1.</_>
        <_>
          10 15 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 3 3 -1.</_>
        <_>
          12 16 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 17 3 -1.</_>
        <_>
          6 3 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 9 2 -1.</_>
        <_>
          14 4 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 6 12 -1.</_>
        <_>
          17 3 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 3 4 -1.</_>
        <_>
          17 14 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 11 10 -1.</_>
        <_>
          0 8 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 1 6 -1.</_>
        <_>
          7 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 22 4 -1.</_>
        <_>
          2 6 22 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 10 3 -1.</_>
        <_>
          3 8 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 4 11 -1.</_>
        <_>
          5 7 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 6 1 -1.</_>
        <_>
          8 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 21 3 -1.</_>
        <_>
          2 13 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 12 1 -1.</_>
        <_>
          10 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 3 5 -1.</_>
        <_>
          16 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 9 -1.</_>
        <_>
          2 6 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 1 -1.</_>
        <_>
          10 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 7 4 9 -1.</_>
        <_>
          20 10 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 5 6 -1.</_>
        <_>
          17 3 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 9 6 -1.</_>
        <_>
          15 3 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 21 4 -1.</_>
        <_>
          3 5 21 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 3 6 -1.</_>
        <_>
          1 12 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 1 10 -1.</_>
        <_>
          4 11 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 19 3 -1.</_>
        <_>
          5 16 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 2 -1.</_>
        <_>
          13 15 1 1 2.</_>
        <_>
          14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 10 6 -1.</_>
        <_>
          9 0 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 8 17 -1.</_>
        <_>
          10 1 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 12 8 -1.</_>
        <_>
          1 14 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 3 1 -1.</_>
        <_>
          14 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 12 8 -1.</_>
        <_>
          16 9 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 7 6 -1.</_>
        <_>
          0 7 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 6 -1.</_>
        <_>
          10 12 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 19 3 -1.</_>
        <_>
          0 12 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 2 -1.</_>
        <_>
          6 3 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 16 2 1 -1.</_>
        <_>
          22 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 18 1 -1.</_>
        <_>
          15 17 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 23 6 -1.</_>
        <_>
          0 15 23 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 3 -1.</_>
        <_>
          9 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 5 -1.</_>
        <_>
          1 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 7 2 -1.</_>
        <_>
          8 17 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 18 3 -1.</_>
        <_>
          4 15 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 3 6 -1.</_>
        <_>
          19 2 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          23 0 1 8 -1.</_>
        <_>
          23 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 7 3 -1.</_>
        <_>
          8 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 2 -1.</_>
        <_>
          14 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 21 12 -1.</_>
        <_>
          7 6 7 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 2 -1.</_>
        <_>
          7 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 12 -1.</_>
        <_>
          10 5 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 4 -1.</_>
        <_>
          14 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 22 3 -1.</_>
        <_>
          2 10 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 11 4 -1.</_>
        <_>
          7 1 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 17 4 -1.</_>
        <_>
          0 1 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 4 8 -1.</_>
        <_>
          19 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 5 3 -1.</_>
        <_>
          10 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 20 14 -1.</_>
        <_>
          11 4 10 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 3 2 -1.</_>
        <_>
          10 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 20 11 -1.</_>
        <_>
          14 2 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 12 6 -1.</_>
        <_>
          17 0 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 4 11 -1.</_>
        <_>
          4 6 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 12 3 -1.</_>
        <_>
          5 4 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 14 3 -1.</_>
        <_>
          4 6 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 15 3 -1.</_>
        <_>
          6 7 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 22 4 -1.</_>
        <_>
          1 10 11 2 2.</_>
        <_>
          12 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 2 4 -1.</_>
        <_>
          17 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 11 4 1 -1.</_>
        <_>
          21 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 1 6 -1.</_>
        <_>
          22 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 4 -1.</_>
        <_>
          0 0 5 2 2.</_>
        <_>
          5 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 1 -1.</_>
        <_>
          1 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 7 6 -1.</_>
        <_>
          0 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 2 -1.</_>
        <_>
          4 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 4 2 -1.</_>
        <_>
          11 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 8 8 -1.</_>
        <_>
          20 10 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 6 -1.</_>
        <_>
          3 0 1 3 2.</_>
        <_>
          4 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 24 7 -1.</_>
        <_>
          8 8 8 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 14 13 -1.</_>
        <_>
          17 2 7 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 14 10 -1.</_>
        <_>
          9 5 7 5 2.</_>
        <_>
          16 10 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 16 3 -1.</_>
        <_>
          3 10 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 4 7 -1.</_>
        <_>
          21 9 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 6 -1.</_>
        <_>
          0 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 4 -1.</_>
        <_>
          5 10 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 18 8 -1.</_>
        <_>
          6 11 18 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 22 3 -1.</_>
        <_>
          0 13 22 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 1 2 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 4 2 -1.</_>
        <_>
          10 13 2 1 2.</_>
        <_>
          12 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 21 3 -1.</_>
        <_>
          2 14 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 10 -1.</_>
        <_>
          3 2 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 12 4 -1.</_>
        <_>
          15 2 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 20 3 -1.</_>
        <_>
          4 5 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 9 6 -1.</_>
        <_>
          6 3 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 13 2 5 -1.</_>
        <_>
          23 13 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 7 3 -1.</_>
        <_>
          6 6 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 16 8 -1.</_>
        <_>
          4 14 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 4 -1.</_>
        <_>
          2 0 2 2 2.</_>
        <_>
          4 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 6 3 -1.</_>
        <_>
          21 2 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 6 2 -1.</_>
        <_>
          18 2 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 2 6 -1.</_>
        <_>
          5 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 3 2 -1.</_>
        <_>
          15 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 7 8 -1.</_>
        <_>
          1 7 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 20 2 -1.</_>
        <_>
          9 13 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 1 8 -1.</_>
        <_>
          3 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 4 -1.</_>
        <_>
          10 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 1 3 -1.</_>
        <_>
          8 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 3 2 6 -1.</_>
        <_>
          21 3 1 3 2.</_>
        <_>
          22 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 5 -1.</_>
        <_>
          9 0 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 12 2 -1.</_>
        <_>
          16 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 9 15 -1.</_>
        <_>
          15 5 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 4 10 -1.</_>
        <_>
          19 11 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 9 1 -1.</_>
        <_>
          16 14 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 5 1 12 -1.</_>
        <_>
          20 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 3 -1.</_>
        <_>
          7 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 15 3 -1.</_>
        <_>
          4 12 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 12 3 -1.</_>
        <_>
          4 13 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 2 6 -1.</_>
        <_>
          12 8 1 3 2.</_>
        <_>
          13 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 4 3 -1.</_>
        <_>
          20 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 6 2 -1.</_>
        <_>
          11 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 22 6 -1.</_>
        <_>
          0 9 22 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 4 -1.</_>
        <_>
          10 14 1 2 2.</_>
        <_>
          11 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 10 3 -1.</_>
        <_>
          7 15 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 12 2 4 -1.</_>
        <_>
          22 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 4 -1.</_>
        <_>
          0 8 1 2 2.</_>
        <_>
          1 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 12 16 -1.</_>
        <_>
          9 6 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 8 4 -1.</_>
        <_>
          17 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 8 3 -1.</_>
        <_>
          16 6 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 2 -1.</_>
        <_>
          14 5 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 18 3 -1.</_>
        <_>
          11 10 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 1 -1.</_>
        <_>
          9 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 4 11 -1.</_>
        <_>
          5 6 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 11 3 -1.</_>
        <_>
          9 7 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 17 3 -1.</_>
        <_>
          3 9 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 21 2 -1.</_>
        <_>
          9 5 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 12 6 -1.</_>
        <_>
          9 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 6 -1.</_>
        <_>
          6 11 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 9 -1.</_>
        <_>
          3 5 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 8 10 -1.</_>
        <_>
          5 5 4 5 2.</_>
        <_>
          9 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 4 14 -1.</_>
        <_>
          7 4 2 7 2.</_>
        <_>
          9 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 6 -1.</_>
        <_>
          3 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 12 3 -1.</_>
        <_>
          7 12 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 9 3 -1.</_>
        <_>
          9 12 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 1 -1.</_>
        <_>
          6 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 12 -1.</_>
        <_>
          2 1 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 21 8 -1.</_>
        <_>
          7 8 7 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 2 2 -1.</_>
        <_>
          16 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 2 -1.</_>
        <_>
          10 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 21 15 -1.</_>
        <_>
          8 6 7 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 3 -1.</_>
        <_>
          1 8 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 20 1 -1.</_>
        <_>
          12 17 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 13 3 -1.</_>
        <_>
          1 10 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 9 -1.</_>
        <_>
          2 7 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 1 2 -1.</_>
        <_>
          1 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 2 -1.</_>
        <_>
          3 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 1 6 -1.</_>
        <_>
          12 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 15 4 -1.</_>
        <_>
          0 4 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 9 3 -1.</_>
        <_>
          5 3 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 4 16 -1.</_>
        <_>
          8 6 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 4 2 -1.</_>
        <_>
          19 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 4 -1.</_>
        <_>
          8 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 5 8 -1.</_>
        <_>
          1 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 2 3 -1.</_>
        <_>
          3 1 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 5 8 -1.</_>
        <_>
          13 2 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 16 4 -1.</_>
        <_>
          7 8 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 6 -1.</_>
        <_>
          1 1 3 3 2.</_>
        <_>
          4 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 18 -1.</_>
        <_>
          1 0 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 1 6 -1.</_>
        <_>
          16 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 13 4 -1.</_>
        <_>
          4 15 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 12 15 -1.</_>
        <_>
          16 6 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 6 8 -1.</_>
        <_>
          15 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 9 3 -1.</_>
        <_>
          4 2 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 2 -1.</_>
        <_>
          6 5 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 6 -1.</_>
        <_>
          1 10 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 15 4 -1.</_>
        <_>
          5 16 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 6 -1.</_>
        <_>
          1 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 21 9 -1.</_>
        <_>
          9 8 7 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 4 3 -1.</_>
        <_>
          1 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 14 3 -1.</_>
        <_>
          2 15 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 3 -1.</_>
        <_>
          11 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 4 4 -1.</_>
        <_>
          20 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 9 5 -1.</_>
        <_>
          7 2 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 2 -1.</_>
        <_>
          2 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 10 3 -1.</_>
        <_>
          8 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 15 1 -1.</_>
        <_>
          6 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 2 4 -1.</_>
        <_>
          4 1 1 2 2.</_>
        <_>
          5 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 11 -1.</_>
        <_>
          4 4 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 6 1 -1.</_>
        <_>
          11 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 20 4 -1.</_>
        <_>
          7 12 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 10 11 -1.</_>
        <_>
          6 1 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 15 4 -1.</_>
        <_>
          6 9 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 3 4 -1.</_>
        <_>
          21 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 9 5 -1.</_>
        <_>
          18 12 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 1 4 -1.</_>
        <_>
          15 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 20 4 -1.</_>
        <_>
          10 9 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 24 4 -1.</_>
        <_>
          0 10 12 2 2.</_>
        <_>
          12 12 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 11 -1.</_>
        <_>
          2 5 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 12 1 -1.</_>
        <_>
          9 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 11 16 -1.</_>
        <_>
          4 6 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 2 2 -1.</_>
        <_>
          21 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 16 3 -1.</_>
        <_>
          3 3 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 14 -1.</_>
        <_>
          1 2 3 7 2.</_>
        <_>
          4 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 11 3 -1.</_>
        <_>
          0 12 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 4 3 -1.</_>
        <_>
          18 2 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 24 14 -1.</_>
        <_>
          0 2 12 7 2.</_>
        <_>
          12 9 12 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 10 4 -1.</_>
        <_>
          14 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 4 2 -1.</_>
        <_>
          12 1 2 1 2.</_>
        <_>
          14 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 6 -1.</_>
        <_>
          1 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 6 -1.</_>
        <_>
          0 6 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 5 3 -1.</_>
        <_>
          10 5 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 2 -1.</_>
        <_>
          8 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 2 3 -1.</_>
        <_>
          9 4 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 16 4 -1.</_>
        <_>
          1 2 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 6 -1.</_>
        <_>
          12 2 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 3 3 -1.</_>
        <_>
          4 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 9 -1.</_>
        <_>
          3 0 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 6 2 -1.</_>
        <_>
          17 1 3 1 2.</_>
        <_>
          20 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 5 16 -1.</_>
        <_>
          11 6 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 13 2 1 -1.</_>
        <_>
          23 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 4 -1.</_>
        <_>
          4 1 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 12 2 -1.</_>
        <_>
          2 5 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 15 12 -1.</_>
        <_>
          8 9 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 3 4 -1.</_>
        <_>
          10 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 4 3 -1.</_>
        <_>
          7 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 5 10 -1.</_>
        <_>
          18 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 8 1 -1.</_>
        <_>
          11 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 8 4 -1.</_>
        <_>
          5 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 8 -1.</_>
        <_>
          12 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 2 2 -1.</_>
        <_>
          0 7 1 1 2.</_>
        <_>
          1 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 2 -1.</_>
        <_>
          1 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 9 3 2 -1.</_>
        <_>
          22 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 2 1 -1.</_>
        <_>
          14 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 2 -1.</_>
        <_>
          1 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 6 -1.</_>
        <_>
          3 10 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 18 4 -1.</_>
        <_>
          5 12 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 18 7 -1.</_>
        <_>
          12 7 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 10 3 -1.</_>
        <_>
          5 4 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 3 2 2 -1.</_>
        <_>
          21 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 21 3 -1.</_>
        <_>
          7 3 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 12 3 -1.</_>
        <_>
          6 1 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 10 -1.</_>
        <_>
          1 2 3 5 2.</_>
        <_>
          4 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 15 12 -1.</_>
        <_>
          11 8 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 12 6 -1.</_>
        <_>
          7 10 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 4 3 4 -1.</_>
        <_>
          22 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 0 2 12 -1.</_>
        <_>
          21 0 1 6 2.</_>
        <_>
          22 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          22 0 1 6 -1.</_>
        <_>
          22 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 11 2 -1.</_>
        <_>
          3 7 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 8 -1.</_>
        <_>
          5 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 15 1 -1.</_>
        <_>
          14 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 6 3 6 -1.</_>
        <_>
          20 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 9 4 -1.</_>
        <_>
          2 5 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 19 3 -1.</_>
        <_>
          1 3 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 4 -1.</_>
        <_>
          1 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 2 -1.</_>
        <_>
          8 11 3 1 2.</_>
        <_>
          11 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 2 -1.</_>
        <_>
          11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 2 18 -1.</_>
        <_>
          12 0 1 9 2.</_>
        <_>
          13 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 2 6 -1.</_>
        <_>
          1 5 1 3 2.</_>
        <_>
          2 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 2 -1.</_>
        <_>
          1 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 12 8 -1.</_>
        <_>
          9 2 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 3 -1.</_>
        <_>
          9 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 16 2 -1.</_>
        <_>
          7 1 8 1 2.</_>
        <_>
          15 2 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 6 2 -1.</_>
        <_>
          18 6 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 13 5 4 -1.</_>
        <_>
          19 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 3 13 -1.</_>
        <_>
          19 3 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 6 6 -1.</_>
        <_>
          9 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 2 4 -1.</_>
        <_>
          14 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 5 6 -1.</_>
        <_>
          9 14 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 5 9 -1.</_>
        <_>
          19 12 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 10 11 -1.</_>
        <_>
          9 7 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 1 2 6 -1.</_>
        <_>
          21 1 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 1 -1.</_>
        <_>
          15 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 1 4 -1.</_>
        <_>
          3 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 1 -1.</_>
        <_>
          7 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 15 3 -1.</_>
        <_>
          2 12 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 6 -1.</_>
        <_>
          0 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 3 3 -1.</_>
        <_>
          4 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 6 -1.</_>
        <_>
          0 3 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 2 2 -1.</_>
        <_>
          3 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 6 10 -1.</_>
        <_>
          16 2 3 5 2.</_>
        <_>
          19 7 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 10 2 8 -1.</_>
        <_>
          20 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 12 8 -1.</_>
        <_>
          15 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 7 4 -1.</_>
        <_>
          4 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 1 -1.</_>
        <_>
          2 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 2 3 -1.</_>
        <_>
          15 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 8 1 -1.</_>
        <_>
          7 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 12 3 -1.</_>
        <_>
          5 3 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 2 -1.</_>
        <_>
          4 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 14 3 -1.</_>
        <_>
          3 12 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 3 1 -1.</_>
        <_>
          12 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 15 3 -1.</_>
        <_>
          1 13 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 3 -1.</_>
        <_>
          6 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 6 -1.</_>
        <_>
          0 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 3 -1.</_>
        <_>
          6 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 3 -1.</_>
        <_>
          0 1 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 4 -1.</_>
        <_>
          0 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 16 10 -1.</_>
        <_>
          15 7 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 16 11 -1.</_>
        <_>
          12 4 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 2 2 -1.</_>
        <_>
          4 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 4 -1.</_>
        <_>
          13 0 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 9 5 -1.</_>
        <_>
          14 3 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 5 -1.</_>
        <_>
          18 1 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 2 -1.</_>
        <_>
          9 13 1 1 2.</_>
        <_>
          10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 3 5 -1.</_>
        <_>
          21 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 8 12 -1.</_>
        <_>
          20 2 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 2 -1.</_>
        <_>
          14 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 12 2 5 -1.</_>
        <_>
          20 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 5 1 3 -1.</_>
        <_>
          21 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 8 4 -1.</_>
        <_>
          16 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 6 9 -1.</_>
        <_>
          20 9 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 10 9 -1.</_>
        <_>
          7 8 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 14 5 -1.</_>
        <_>
          9 11 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 5 -1.</_>
        <_>
          7 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 5 8 -1.</_>
        <_>
          0 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 2 -1.</_>
        <_>
          3 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 7 6 -1.</_>
        <_>
          2 4 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 13 -1.</_>
        <_>
          11 1 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 2 2 12 -1.</_>
        <_>
          20 2 1 6 2.</_>
        <_>
          21 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 9 1 -1.</_>
        <_>
          3 4 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 18 -1.</_>
        <_>
          3 0 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 2 10 -1.</_>
        <_>
          13 2 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 2 -1.</_>
        <_>
          9 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 12 3 -1.</_>
        <_>
          7 9 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 5 16 -1.</_>
        <_>
          17 6 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 7 8 -1.</_>
        <_>
          17 13 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 16 -1.</_>
        <_>
          1 6 18 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 1 2 -1.</_>
        <_>
          10 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 10 -1.</_>
        <_>
          6 0 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 8 -1.</_>
        <_>
          7 0 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 6 -1.</_>
        <_>
          0 6 3 3 2.</_>
        <_>
          3 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 9 6 -1.</_>
        <_>
          13 10 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 23 9 -1.</_>
        <_>
          1 11 23 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 4 -1.</_>
        <_>
          5 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 3 3 -1.</_>
        <_>
          7 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 12 10 -1.</_>
        <_>
          16 3 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 6 6 -1.</_>
        <_>
          21 0 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 4 -1.</_>
        <_>
          0 3 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 12 3 4 -1.</_>
        <_>
          21 12 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 2 -1.</_>
        <_>
          4 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 8 5 -1.</_>
        <_>
          13 4 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 20 15 -1.</_>
        <_>
          11 2 10 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 2 3 -1.</_>
        <_>
          9 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 5 3 -1.</_>
        <_>
          11 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 10 4 -1.</_>
        <_>
          8 0 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 3 8 -1.</_>
        <_>
          5 11 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 6 2 10 -1.</_>
        <_>
          21 11 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 4 1 -1.</_>
        <_>
          2 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 2 2 -1.</_>
        <_>
          11 16 1 1 2.</_>
        <_>
          12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 2 3 14 -1.</_>
        <_>
          22 2 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 4 4 -1.</_>
        <_>
          10 11 2 2 2.</_>
        <_>
          12 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 20 3 -1.</_>
        <_>
          4 7 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 6 6 -1.</_>
        <_>
          5 9 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 15 2 3 -1.</_>
        <_>
          20 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 7 -1.</_>
        <_>
          2 3 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 2 1 -1.</_>
        <_>
          6 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 4 14 -1.</_>
        <_>
          4 1 2 7 2.</_>
        <_>
          6 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 2 -1.</_>
        <_>
          2 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 16 -1.</_>
        <_>
          1 0 2 8 2.</_>
        <_>
          3 8 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 16 3 -1.</_>
        <_>
          7 12 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 17 3 1 -1.</_>
        <_>
          20 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 12 3 -1.</_>
        <_>
          4 6 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 12 1 -1.</_>
        <_>
          10 6 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 24 4 -1.</_>
        <_>
          6 6 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 4 1 -1.</_>
        <_>
          10 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          21 1 2 16 -1.</_>
        <_>
          21 1 1 8 2.</_>
        <_>
          22 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 10 -1.</_>
        <_>
          14 8 1 5 2.</_>
        <_>
          15 13 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 3 3 -1.</_>
        <_>
          14 11 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 21 3 -1.</_>
        <_>
          1 11 21 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 8 1 -1.</_>
        <_>
          10 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 8 6 -1.</_>
        <_>
          7 14 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 2 4 -1.</_>
        <_>
          0 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 21 3 -1.</_>
        <_>
          9 7 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 7 6 -1.</_>
        <_>
          13 11 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 10 3 -1.</_>
        <_>
          12 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 1 -1.</_>
        <_>
          13 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 16 1 2 -1.</_>
        <_>
          16 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 11 3 -1.</_>
        <_>
          9 2 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 4 -1.</_>
        <_>
          1 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 6 2 -1.</_>
        <_>
          18 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 8 6 -1.</_>
        <_>
          16 7 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 2 -1.</_>
        <_>
          5 12 2 1 2.</_>
        <_>
          7 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 15 1 3 -1.</_>
        <_>
          19 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 4 8 -1.</_>
        <_>
          5 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 22 4 -1.</_>
        <_>
          0 10 11 2 2.</_>
        <_>
          11 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 3 2 -1.</_>
        <_>
          1 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 12 9 -1.</_>
        <_>
          6 9 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 6 -1.</_>
        <_>
          15 3 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 2 2 -1.</_>
        <_>
          12 5 1 1 2.</_>
        <_>
          13 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 1 16 -1.</_>
        <_>
          9 10 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 9 6 -1.</_>
        <_>
          13 8 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 6 4 -1.</_>
        <_>
          19 5 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 12 -1.</_>
        <_>
          7 3 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 4 1 -1.</_>
        <_>
          19 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 16 12 -1.</_>
        <_>
          7 12 16 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 8 -1.</_>
        <_>
          0 8 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 16 4 -1.</_>
        <_>
          5 15 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 2 -1.</_>
        <_>
          3 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 6 13 -1.</_>
        <_>
          9 3 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 12 -1.</_>
        <_>
          18 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 5 3 -1.</_>
        <_>
          8 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 20 11 -1.</_>
        <_>
          13 3 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 9 3 -1.</_>
        <_>
          9 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 9 2 -1.</_>
        <_>
          9 6 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 24 5 -1.</_>
        <_>
          6 13 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 4 4 -1.</_>
        <_>
          19 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 14 -1.</_>
        <_>
          0 1 1 7 2.</_>
        <_>
          1 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 6 -1.</_>
        <_>
          5 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 8 8 -1.</_>
        <_>
          16 12 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 7 3 -1.</_>
        <_>
          12 10 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 7 12 -1.</_>
        <_>
          17 4 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 3 -1.</_>
        <_>
          10 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 3 3 -1.</_>
        <_>
          15 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 14 2 1 -1.</_>
        <_>
          21 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 16 10 -1.</_>
        <_>
          8 0 8 5 2.</_>
        <_>
          16 5 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 2 4 -1.</_>
        <_>
          4 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 12 -1.</_>
        <_>
          0 3 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 14 2 -1.</_>
        <_>
          6 0 7 1 2.</_>
        <_>
          13 1 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 3 -1.</_>
        <_>
          6 1 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 6 1 -1.</_>
        <_>
          10 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 6 6 -1.</_>
        <_>
          8 1 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 9 5 -1.</_>
        <_>
          8 2 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 15 2 -1.</_>
        <_>
          2 7 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 0 4 14 -1.</_>
        <_>
          21 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 16 5 -1.</_>
        <_>
          7 8 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 1 6 -1.</_>
        <_>
          2 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 9 8 -1.</_>
        <_>
          8 2 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 12 -1.</_>
        <_>
          0 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 3 -1.</_>
        <_>
          4 0 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 9 5 -1.</_>
        <_>
          18 5 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 22 11 -1.</_>
        <_>
          11 5 11 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 2 16 -1.</_>
        <_>
          17 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 7 3 -1.</_>
        <_>
          3 6 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 4 -1.</_>
        <_>
          1 1 2 2 2.</_>
        <_>
          3 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 4 -1.</_>
        <_>
          7 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 2 -1.</_>
        <_>
          9 9 1 1 2.</_>
        <_>
          10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          20 9 4 8 -1.</_>
        <_>
          20 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 14 -1.</_>
        <_>
          3 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 3 -1.</_>
        <_>
          13 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 6 -1.</_>
        <_>
          2 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 4 -1.</_>
        <_>
          0 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 13 4 -1.</_>
        <_>
          5 1 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 14 6 -1.</_>
        <_>
          0 5 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 24 10 -1.</_>
        <_>
          6 1 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 9 8 -1.</_>
        <_>
          18 10 3 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 20 2 -1.</_>
        <_>
          7 3 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 5 3 -1.</_>
        <_>
          14 16 5 1 3.</_></rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
